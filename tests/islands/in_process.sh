#!/usr/bin/env bash
# In-process islands (gnp run --islands K): thread counts and resume give the same bytes; bad
# island settings and a changed island count are refused with exit 2; SIGINT stops every
# island after the same generation and the resumed run ends like an uninterrupted one.
source "$(dirname "$0")/../cli/lib.bash"
source "$(dirname "$0")/islands.bash"
island_config 12 >cfg.json
"$GNP" run --config cfg.json --islands 3 --threads 2 --out full --quiet
[[ -f full/checkpoints/manifest-000011.json ]] || fail "no final manifest"
[[ $(wc -l <full/stats.csv) -eq $((1 + 3 * 12)) ]] || fail "merged stats.csv: expected 36 rows"
"$GNP" run --config cfg.json --islands 3 --threads 1 --out part --quiet --generations 5
"$GNP" resume part --generations 12 --threads 2 --quiet
same_islands full part 3 --final-only
echo "threads 2 vs 1 + resume: identical"

expect_bad_input "cannot resume with 2" "$GNP" resume part --islands 2 --quiet
island_config 5 'c["islands"]["migrants"] = 24' >bad.json
expect_bad_input "islands.migrants" "$GNP" run --config bad.json --out bad1 --quiet
island_config 5 'c["islands"]["topology"] = "star"' >bad.json
expect_bad_input "islands.topology" "$GNP" run --config bad.json --out bad2 --quiet
island_config 5 'c["islands"]["count"] = 0' >bad.json
expect_bad_input "islands.count: must be >= 1" "$GNP" run --config bad.json --out bad3 --quiet
expect_bad_input "--islands: must be >= 1" "$GNP" run --config cfg.json --islands 0 --out bad4 --quiet
echo "bad island input: exit 2"

# Sanitizer builds are several times slower already; a cheaper fitness keeps the test short.
cost=3000
[[ ${GNP_TEST_PROFILE:-} == sanitize ]] && cost=500
island_config 40 "c['problem'] = {'id': 'rastrigin', 'params': {'cost_iterations': $cost}}" >slow.json
"$GNP" run --config slow.json --islands 2 --threads 1 --out ref --quiet
"$GNP" run --config slow.json --islands 2 --threads 1 --out cut --quiet 2>err.txt &
pid=$!
for _ in $(seq 1 600); do
  [[ -f cut/checkpoints/manifest-000002.json ]] && break
  sleep 0.05
done
kill -s INT "$pid"
status=0
wait "$pid" || status=$?
[[ $status -eq 130 ]] || fail "SIGINT: expected exit 130, got $status ($(cat err.txt))"
grep -q "gnp resume cut" err.txt || fail "no resume hint in: $(cat err.txt)"
last=$(ls cut/checkpoints | tail -n 1)
[[ $last != manifest-000039.json ]] || fail "SIGINT arrived too late to test anything"
a=$(ls cut/island-0/checkpoints | tail -n 1)
b=$(ls cut/island-1/checkpoints | tail -n 1)
[[ $a == "$b" && $last == manifest-${a#gen-} ]] || fail "islands stopped apart: $a, $b, $last"
"$GNP" resume cut --threads 2 --quiet
same_islands ref cut 2
echo "SIGINT after $last: all islands stopped together; resumed run identical"

#!/usr/bin/env bash
# `gnp eval` on its three sources: a registered controller, a trained model file (greedy and
# --online), and the top individuals of a GNP run directory; bad sources exit 2.
source "$(dirname "$0")/lib.bash"
"$GNP" eval --controller pursue --episodes 2 --steps 300 --json >pursue.json
"$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["summary"]["balls_reached"] > 0, d["summary"]' pursue.json ||
  fail "pursue reached no ball"

"$GNP" train --config "$SRC/configs/train/fuzzy-rl.json" --out model.json >/dev/null
"$GNP" eval --model model.json --episodes 2 --steps 300 --json >greedy.json
"$GNP" eval --model model.json --episodes 2 --steps 300 --json >greedy2.json
cmp -s greedy.json greedy2.json || fail "a greedy model evaluation is not repeatable"
"$GNP" eval --model model.json --online --episodes 2 --steps 300 --json >online.json
"$PY" - greedy.json online.json <<'PY' || fail "model evaluation output is wrong"
import json, sys
g, o = (json.load(open(f)) for f in sys.argv[1:3])
assert g["summary"]["balls_reached"] > 0, g["summary"]
assert g["controller"]["online"] is False and o["controller"]["online"] is True
PY

"$PY" - "$SRC/configs/gnp-pursuit.json" >small.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["population_size"] = 20
c["problem"]["params"]["episodes"] = 1
c["problem"]["params"]["episode"] = {"steps": 200}
for stage in c["pipeline"]:
    if stage["id"] == "vary":
        stage["params"]["crossover_offspring"] = 8
        stage["params"]["mutation_offspring"] = 11
c["stop"] = {"generations": 2}
print(json.dumps(c))
PY
"$GNP" run --config small.json --out run --quiet --threads 2
"$GNP" eval run --top 3 --episodes 2 --json --threads 1 >top1.json
"$GNP" eval run --top 3 --episodes 2 --json --threads 2 >top2.json
cmp -s top1.json top2.json || fail "top-K evaluation depends on the thread count"
"$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["rows"]) == 3 and d["rows"][0]["rank"] == 1, d' top1.json ||
  fail "top-K table is wrong"
[[ $("$GNP" eval run --top 2 --episodes 1) == *"rank"* ]] || fail "top-K table has no header"

expect_bad_input "missing.json: cannot open file" "$GNP" eval --model missing.json
expect_bad_input "--top" "$GNP" eval run --top 0
expect_bad_input "not a run directory" "$GNP" eval nowhere
echo "eval sources: ok"

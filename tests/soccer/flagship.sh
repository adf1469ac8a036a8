#!/usr/bin/env bash
# The flagship pipeline on a small version of configs/gnp-frl.json: node models trained and
# cached by config hash, hill-climbing counted in the budget, byte-identical runs at 1 and 2
# threads and across resume, and the after-run test of the best against references on the test
# battery: the same reference rows whatever generation the run stopped at, and the same numbers
# as `gnp eval RUN --top 1`.
source "$(dirname "$0")/../cli/lib.bash"
"$PY" - "$SRC/configs/gnp-frl.json" small.json <<'PYEOF'
import json, re, sys
text = open(sys.argv[1]).read()
c = json.loads(re.sub(r"^\s*//.*$", "", text, flags=re.M))
c["population_size"] = 16
# Short node training: the pipeline is under test here, not the behaviours (docs/controllers.md).
for entry in c["genome"]["params"]["library"]:
    if isinstance(entry, dict) and entry.get("id") == "controller":
        ctrl = entry["params"]["controller"]
        if isinstance(ctrl, dict) and ctrl.get("id") == "trained":
            train = ctrl["params"]["train"]
            train["steps"], train["epsilon"]["steps"] = 20000, 15000
c["genome"]["params"]["nodes_per_function"] = 2
p = c["problem"]["params"]
p["episodes"] = 2
p["episode"] = {"steps": 200}
vary = c["pipeline"][-1]["params"]
vary["elites"], vary["crossover_offspring"], vary["mutation_offspring"] = 1, 6, 9
for st in c["pipeline"]:
    if st["id"] == "hill-climb":
        st["params"].update({"top_k": 2, "attempts": 3})
c["stop"] = {"generations": 100000, "max_evaluations": 5 * (16 + 2 * 3)}
c["checkpoint"] = {"keep_last": 10, "keep_every": 0}
test = c["after_run"][0]["params"]
test["scenarios"] = ["test-set", "close-to-wall-1"]
test["episodes"] = 2
# Run A's fittest individual as a reference must match the "best" row of A, and of B and part,
# which must be the same runs.
test["references"] = test["references"][:1] + [
    {"name": "self", "controller": {"id": "gnp-run", "params": {"run": "A"}}}]
json.dump(c, open(sys.argv[2], "w"), indent=1)
PYEOF

"$GNP" run --config small.json --threads 1 --out A >A.out 2>A.err
grep -q "training node model fuzzy-rl " A.err || fail "the pursuit node model was not trained"
grep -q "training node model fuzzy-rl-avoid" A.err || fail "the avoidance node model was not trained"
grep -q "training node model fuzzy-rl-multi" A.err || fail "the near-wall node model was not trained"
ls A/models/fuzzy-rl-*.json >/dev/null || fail "no cached models in A/models"
[[ $(wc -l <A/stats.csv) -eq 6 ]] || fail "expected 5 generations (the budget), got $(wc -l <A/stats.csv) rows"
"$PY" - A/stats.csv <<'PYEOF' || fail "hill-climbing evaluations are not counted"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [int(r["evaluations"]) for r in rows] == [22 * (g + 1) for g in range(5)], rows
assert all(float(r["top3_mean"]) <= float(r["best"]) for r in rows)
PYEOF

"$GNP" run --config small.json --threads 2 --out B --quiet >B.out
same_run A B
cmp A/final_test.csv B/final_test.csv || fail "the after-run test differs between 1 and 2 threads"

# Resume: models come from the run's cache, nothing is retrained, the result is the same.
"$GNP" run --config small.json --threads 2 --out part --quiet --max-evaluations 44
"$GNP" resume part --max-evaluations 110 --threads 1 >part.out 2>part.err
grep -q "training node model" part.err && fail "resume retrained a cached node model"
same_run A part --final-only
cmp A/final_test.csv part/final_test.csv || fail "the after-run test differs after resume"

# The table: every controller on every scenario and over all; the run's own best as a reference
# meets the same starts and scores exactly as the "best" row.
"$PY" - A/final_test.json <<'PYEOF' || fail "bad after-run test"
import json, sys
rows = json.load(open(sys.argv[1]))["rows"]
cells = {(r["controller"], r["scenario"]): r for r in rows}
for c in ("best", "fuzzy-rl", "self"):
    for s in ("test-set", "close-to-wall-1", "all"):
        assert (c, s) in cells, (c, s)
for s in ("test-set", "close-to-wall-1", "all"):
    assert cells[("best", s)]["fitness"] == cells[("self", s)]["fitness"], s
    assert cells[("best", s)]["metrics"] == cells[("self", s)]["metrics"], s
assert cells[("best", "all")]["episodes"] == 4
PYEOF
grep -q "^best  *test-set" A.out || fail "no summary table on standard output"
# The same test as `gnp eval RUN --top 1`, on both scenarios.
for sc in test-set close-to-wall-1; do
  "$GNP" eval A --top 1 --scenario $sc --episodes 2 --json >top-$sc.json
  "$PY" - top-$sc.json A/final_test.json $sc <<'PYEOF' || fail "gnp eval --top 1 disagrees with the after-run test on $sc"
import json, sys
top = json.load(open(sys.argv[1]))["rows"][0]
rows = json.load(open(sys.argv[2]))["rows"]
best = next(r for r in rows if r["controller"] == "best" and r["scenario"] == sys.argv[3])
assert top["test_fitness"] == best["fitness"], (top["test_fitness"], best["fitness"])
assert top["metrics"] == best["metrics"], (top["metrics"], best["metrics"])
PYEOF
done
cp top-test-set.json top.json

# The reference rows do not depend on how long the run lasted: runs of 2 and 3 generations (the
# budget lifted) test the references on the same battery and write the same rows.
for g in 2 3; do
  "$GNP" run --config small.json --threads 2 --out G$g --quiet --generations $g \
    --max-evaluations 0 >G$g.out || fail "the $g-generation run failed"
  [[ $(wc -l <G$g/stats.csv) -eq $((g + 1)) ]] || fail "G$g did not run $g generations"
  grep -v '^best,' G$g/final_test.csv >G$g.references
done
[[ $(wc -l <G2.references) -gt 6 ]] || fail "no reference rows in G2/final_test.csv"
cmp G2.references G3.references || fail "the reference rows differ between 2 and 3 generations"
cmp G2.references <(grep -v '^best,' A/final_test.csv) ||
  fail "the reference rows differ between runs of 2 and of 5 generations"

# A foreign file under a cached model's name is not trusted: it is trained again.
for f in A/models/fuzzy-rl-avoid-*.json; do echo '{"format": "gnp.model"}' >"$f"; done
"$GNP" eval A --top 1 --scenario test-set --episodes 2 --json >top2.json 2>eval.err
cmp <("$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))["rows"][0]["test_fitness"])' top.json) \
    <("$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))["rows"][0]["test_fitness"])' top2.json) ||
  fail "a retrained model gave another result"

expect_bad_input "after_run[0].params.references[0].name" \
  "$GNP" run --config <("$PY" -c '
import json; c = json.load(open("small.json"))
c["after_run"][0]["params"]["references"][0]["name"] = "best"
print(json.dumps(c))') --out bad --quiet
echo "flagship: models cached, budget counted, threads and resume identical, test consistent"

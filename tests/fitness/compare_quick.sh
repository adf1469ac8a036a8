#!/usr/bin/env bash
# `gnp compare --quick` on the shipped suite (configs/compare.json) with two seeds: every method
# is made and tested, the summary has finite confidence intervals, a second invocation redoes
# nothing and writes the same bytes, another thread count gives the same summary, the figures
# are drawn, and bad configs exit 2 naming the field.
source "$(dirname "$0")/../cli/lib.bash"

# Method configs name their files relative to the source tree, like every shipped config.
in_src() { (cd "$SRC" && "$@"); }

in_src "$GNP" compare --config configs/compare.json --out "$WORK/r1" --quick --seeds 2 --threads 2 \
  --quiet >/dev/null || fail "gnp compare --quick failed"
for f in summary.csv summary.json timing.csv README.md; do
  [[ -s $WORK/r1/$f ]] || fail "no $f"
done

"$PY" - "$SRC/configs/compare.json" "$WORK/r1" <<'PY' || fail "the summary is wrong"
import csv, json, math, os, re, sys
text = open(sys.argv[1]).read()
config = json.loads(re.sub(r"^\s*//.*$", "", text, flags=re.M))
report = sys.argv[2]
names = [m["name"] for m in config["methods"]]
rows = list(csv.DictReader(open(os.path.join(report, "summary.csv"))))
scopes = ["all"] + config["test"]["scenarios"]
assert [(r["method"], r["scope"]) for r in rows] == [(n, s) for n in names for s in scopes], rows
for r in rows:
    assert r["seeds"] == "2", r
    for key, value in r.items():
        if key.endswith("_mean") or key.endswith("_ci95"):
            # No ball reached by either seed leaves the time to reach undefined, nothing else.
            if key.startswith("mean_time_to_reach_s") and value == "nan":
                continue
            assert math.isfinite(float(value)), (r["method"], r["scope"], key, value)
summary = json.load(open(os.path.join(report, "summary.json")))
assert summary["quick"] is True and summary["seeds"] == [1, 2]
assert [m["name"] for m in summary["methods"]] == names
for m in config["methods"]:
    for s in (1, 2):
        d = os.path.join(report, "methods", m["name"], f"seed-{s}")
        assert os.path.exists(os.path.join(d, "test.json")), d
        if m["kind"] == "train":
            assert os.path.exists(os.path.join(d, "curve.csv")), d
            assert os.path.exists(os.path.join(d, "model.json")), d
        if m["kind"] == "evolve":
            assert os.path.exists(os.path.join(d, "run", "stats.csv")), d
            assert os.path.exists(os.path.join(d, "run", "best.json")), d
    traces = os.path.join(report, "methods", m["name"], "seed-1", "traces")
    assert sorted(os.listdir(traces)) == [t + ".csv" for t in config["test"]["traces"]], traces
# Costs: trained methods count steps, evolved ones evaluations; fixed controllers nothing.
all_rows = {r["method"]: r for r in rows if r["scope"] == "all"}
for m in config["methods"]:
    r = all_rows[m["name"]]
    if m["kind"] == "controller":
        assert float(r["simulated_steps_mean"]) == 0, r
    else:
        assert float(r["simulated_steps_mean"]) > 0, r
    assert (float(r["evaluations_mean"]) > 0) == (m["kind"] == "evolve"), r
readme = open(os.path.join(report, "README.md")).read()
for m in config["methods"]:
    assert m["label"] in readme, m["label"]
assert "## Features" in readme and "±" in readme
PY

# Resumable: nothing is redone (no test.json is rewritten) and the summary is the same bytes.
cp "$WORK/r1/summary.csv" "$WORK/summary-first.csv"
cp "$WORK/r1/summary.json" "$WORK/summary-first.json"
stamp() { find "$WORK/r1/methods" -name test.json -printf '%p %T@\n' | sort; }
before=$(stamp)
out=$(in_src "$GNP" compare --config configs/compare.json --out "$WORK/r1" --quick --seeds 2 \
  --threads 2 2>&1) || fail "the second invocation failed: $out"
[[ $(stamp) == "$before" ]] || fail "the second invocation redid finished method-seeds"
[[ $(grep -c "done before, kept" <<<"$out") -eq $(grep -c test.json <<<"$before") ]] ||
  fail "the second invocation did not keep every method-seed: $out"
cmp -s "$WORK/r1/summary.csv" "$WORK/summary-first.csv" || fail "summary.csv changed on the second invocation"
cmp -s "$WORK/r1/summary.json" "$WORK/summary-first.json" || fail "summary.json changed on the second invocation"

# Deterministic at any thread count.
in_src "$GNP" compare --config configs/compare.json --out "$WORK/r2" --quick --seeds 2 --threads 1 \
  --quiet >/dev/null || fail "gnp compare --threads 1 failed"
cmp -s "$WORK/r1/summary.csv" "$WORK/r2/summary.csv" || fail "summary.csv depends on the thread count"
cmp -s "$WORK/r1/summary.json" "$WORK/r2/summary.json" || fail "summary.json depends on the thread count"

# The figures (the GNP graphs only where Graphviz is installed).
if "$PY" -c 'import matplotlib' 2>/dev/null; then
  "$PY" "$SRC/tools/plot_report.py" "$WORK/r1" --gnp "$GNP" >/dev/null || fail "plot_report.py failed"
  for f in learning_angle_50 learning_angle_500 learning_close_wall_500 evolution_best \
    hill_climbing_top3 traces; do
    [[ -s $WORK/r1/figures/$f.png && -s $WORK/r1/figures/$f.svg ]] || fail "no figure $f"
  done
else
  echo "compare quick: matplotlib missing (apt-get install -y python3-matplotlib), figures not drawn"
fi

# Bad input: one message naming the field, exit 2.
bad_config() {
  "$PY" - "$SRC/configs/compare.json" "$WORK/$1" "$2" <<'PY'
import json, re, sys
config = json.loads(re.sub(r"^\s*//.*$", "", open(sys.argv[1]).read(), flags=re.M))
exec(sys.argv[3])
json.dump(config, open(sys.argv[2], "w"))
PY
}
bad_config kind.json 'config["methods"][0]["kind"] = "bogus"'
expect_bad_input "$WORK/kind.json: methods[0].kind: unknown method kind 'bogus'" \
  in_src "$GNP" compare --config "$WORK/kind.json" --out "$WORK/bad" --quick
bad_config missing.json 'config["methods"][2]["config"] = "configs/train/missing.json"'
expect_bad_input "methods[2].config: no such file 'configs/train/missing.json'" \
  in_src "$GNP" compare --config "$WORK/missing.json" --out "$WORK/bad" --quick
bad_config seeds.json 'config["seeds"] = [1, 1]'
expect_bad_input "seeds[1]: seed 1 is listed twice" \
  in_src "$GNP" compare --config "$WORK/seeds.json" --out "$WORK/bad" --quick
expect_bad_input "--seeds: must be in [1, 100000], got 0" \
  in_src "$GNP" compare --config configs/compare.json --out "$WORK/bad" --quick --seeds 0
expect_bad_input "configs/none.json: cannot open" \
  in_src "$GNP" compare --config configs/none.json --out "$WORK/bad"
[[ ! -e $WORK/bad ]] || fail "a refused config left a report directory"
echo "compare quick: ok"

#!/usr/bin/env bash
# `gnp compare --quick` on the shipped suite (configs/compare.json) with two seeds: every method
# is made and tested, the summary has finite confidence intervals and the significance columns,
# the flagship row is what `gnp eval RUN --top 1` gives for the same run, a second invocation
# redoes nothing and writes the same bytes, another thread count gives the same summary, an
# edited method config redoes that method only, the figures are drawn, and bad configs exit 2
# naming the field.
source "$(dirname "$0")/../cli/lib.bash"

# Method configs name their files relative to the source tree, like every shipped config.
in_src() { (cd "$SRC" && "$@"); }

in_src "$GNP" compare --config configs/compare.json --out "$WORK/r1" --quick --seeds 2 --threads 2 \
  --quiet >/dev/null || fail "gnp compare --quick failed"
for f in summary.csv summary.json comparisons.csv timing.csv README.md; do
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
    assert sorted(os.listdir(traces)) == sorted(
        [t + ".csv" for t in config["test"]["traces"]] +
        [t + ".html" for t in config["test"]["traces"]]), traces
    # Each replay page is self-contained and, for an evolved row, carries the graph.
    for t in config["test"]["traces"]:
        page = open(os.path.join(traces, t + ".html")).read()
        assert "<html" in page.lower() and 'src="http' not in page and 'href="http' not in page, t
        assert (m["kind"] == "evolve") == ('"graph":null' not in page), (m["name"], t)
    assert f"methods/{m['name']}/seed-1/traces/" in open(os.path.join(report, "README.md")).read()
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
assert "## Which differences are significant" in readme
# Every method against the reference in summary.csv; the reference's own columns empty.
for r in rows:
    p = r["fitness_welch_p_holm"]
    if r["method"] == config["reference"]:
        assert p == "", r
    else:
        assert 0 <= float(p) <= 1 and float(p) >= float(r["fitness_welch_p"]), r
        assert -1 <= float(r["fitness_cliffs_delta"]) <= 1, r
# The family: the reference against every other method, then the pairs not already in it.
family = [(c["method"], c["versus"]) for c in summary["comparisons"]["family"]]
ref = config["reference"]
assert family[:len(names) - 1] == [(n, ref) for n in names if n != ref], family
for a, b in config["pairs"]:
    assert (a, b) in family or (b, a) in family, (a, b)
comparisons = list(csv.DictReader(open(os.path.join(report, "comparisons.csv"))))
tested = [m["name"] for m in summary["metrics"] if m["tested"]]
assert len(comparisons) == len(scopes) * len(tested) * len(family), len(comparisons)
for c in comparisons:
    # Two seeds each, no ties: the exact Mann-Whitney distribution (p >= 1/3).
    if c["mwu_method"] == "exact":
        assert float(c["mwu_p"]) >= 1 / 3 - 1e-12, c
PY

# The flagship row is what `gnp eval RUN --top 1` measures for its run on the same battery.
for sc in close-to-wall-1 test-set; do
  in_src "$GNP" eval "$WORK/r1/methods/gnp-frl/seed-1/run" --top 1 --scenario $sc --episodes 2 \
    --json >"$WORK/top-$sc.json" || fail "gnp eval of the flagship's run failed"
  "$PY" - "$WORK/top-$sc.json" "$WORK/r1/methods/gnp-frl/seed-1/test.json" $sc <<'PY' ||
import json, sys
top = json.load(open(sys.argv[1]))["rows"][0]
test = json.load(open(sys.argv[2]))
cell = next(s for s in test["scenarios"] if s["scenario"] == sys.argv[3])
assert top["test_fitness"] == cell["fitness"], (top["test_fitness"], cell["fitness"])
assert top["metrics"] == cell["metrics"], (top["metrics"], cell["metrics"])
PY
    fail "gnp eval --top 1 and the report's flagship row disagree on $sc"
done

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

# Deterministic at any thread count. A second whole comparison on one thread is half of this
# test's time under the sanitizers and finds no race there (one thread has none to find), so the
# sanitizer stages check the two-thread runs and the release stage compares the thread counts.
if [[ ${GNP_TEST_PROFILE:-} != sanitize ]]; then
  in_src "$GNP" compare --config configs/compare.json --out "$WORK/r2" --quick --seeds 2 \
    --threads 1 --quiet >/dev/null || fail "gnp compare --threads 1 failed"
  cmp -s "$WORK/r1/summary.csv" "$WORK/r2/summary.csv" || fail "summary.csv depends on the thread count"
  cmp -s "$WORK/r1/summary.json" "$WORK/r2/summary.json" ||
    fail "summary.json depends on the thread count"
  cmp -s "$WORK/r1/comparisons.csv" "$WORK/r2/comparisons.csv" ||
    fail "comparisons.csv depends on the thread count"
fi

# An edited method config redoes that method's seeds, and only them.
"$PY" - "$SRC/configs/compare.json" "$SRC/configs/train/fuzzy-rl.json" "$WORK" <<'PY'
import json, os, re, sys
strip = lambda f: json.loads(re.sub(r"^\s*//.*$", "", open(f).read(), flags=re.M))
config, train, work = strip(sys.argv[1]), strip(sys.argv[2]), sys.argv[3]
train["alpha"] = 0.2
json.dump(train, open(os.path.join(work, "fuzzy-rl-edited.json"), "w"))
for m in config["methods"]:
    if m["name"] == "fuzzy-rl":
        m["config"] = os.path.join(work, "fuzzy-rl-edited.json")
json.dump(config, open(os.path.join(work, "compare-edited.json"), "w"))
PY
before=$(stamp)
in_src "$GNP" compare --config "$WORK/compare-edited.json" --out "$WORK/r1" --quick --seeds 2 \
  --threads 2 --quiet >/dev/null || fail "the invocation with an edited config failed"
after=$(stamp)
# (diff exits 1 when the lists differ, which is expected here.)
changed=$( (diff <(echo "$before") <(echo "$after") || true) | grep '^>' | sed 's/^> //; s/ .*//' |
  sort)
expected=$(printf '%s\n' "$WORK/r1/methods/fuzzy-rl/seed-1/test.json" \
  "$WORK/r1/methods/fuzzy-rl/seed-2/test.json")
[[ $changed == "$expected" ]] || fail "an edited config redid other method-seeds: $changed"
cmp -s "$WORK/r1/summary.csv" "$WORK/summary-first.csv" &&
  fail "the summary did not change with the edited method"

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
expect_bad_input "$WORK/kind.json: methods[0].kind: must be one of controller, train, evolve" \
  in_src "$GNP" compare --config "$WORK/kind.json" --out "$WORK/bad" --quick
bad_config missing.json 'config["methods"][2]["config"] = "configs/train/missing.json"'
expect_bad_input "methods[2].config: no such file 'configs/train/missing.json'" \
  in_src "$GNP" compare --config "$WORK/missing.json" --out "$WORK/bad" --quick
bad_config seeds.json 'config["seeds"] = [1, 1]'
bad_config ref.json 'config["reference"] = "gnp-frll"'
expect_bad_input "$WORK/ref.json: reference: 'gnp-frll' is not one of the methods" \
  in_src "$GNP" compare --config "$WORK/ref.json" --out "$WORK/bad" --quick
expect_bad_input "seeds[1]: seed 1 is listed twice" \
  in_src "$GNP" compare --config "$WORK/seeds.json" --out "$WORK/bad" --quick
expect_bad_input "--seeds: must be in [1, 100000], got 0" \
  in_src "$GNP" compare --config configs/compare.json --out "$WORK/bad" --quick --seeds 0
expect_bad_input "configs/none.json: cannot open" \
  in_src "$GNP" compare --config configs/none.json --out "$WORK/bad"
[[ ! -e $WORK/bad ]] || fail "a refused config left a report directory"
echo "compare quick: ok"

#!/usr/bin/env bash
# GNP-RL pursuit (a short version of configs/gnp-rl-pursuit.json): threads 1 and 2 give
# byte-identical checkpoints and stats, a resumed run equals the uninterrupted one, and the
# checkpoints hold Q-values learned online.
source "$(dirname "$0")/../cli/lib.bash"
"$PY" - "$SRC/configs/gnp-rl-pursuit.json" short.json <<'PYEOF'
import json, sys
c = json.load(open(sys.argv[1]))
c["population_size"] = 24
c["genome"]["params"]["nodes_per_function"] = 2
c["problem"]["params"]["episodes"] = 2
c["problem"]["params"]["episode"] = {"steps": 200}
vary = c["pipeline"][-1]["params"]
vary["elites"], vary["crossover_offspring"], vary["mutation_offspring"] = 1, 10, 13
c["checkpoint"] = {"keep_last": 10, "keep_every": 0, "coalesce": False}  # sets compared
json.dump(c, open(sys.argv[2], "w"), indent=1)
PYEOF
# Byte for byte, not only as JSON: everything before the timing object (the last key but one).
same_bytes() {
  "$PY" - "$@" <<'PYEOF' || fail "checkpoint bytes differ between $1 and $2"
import os, sys
a, b = sys.argv[1] + "/checkpoints", sys.argv[2] + "/checkpoints"
names = sorted(n for n in os.listdir(a) if n.endswith(".json"))
assert names, a
if sys.argv[3:] == ["--final-only"]:
    names = names[-1:]
for n in names:
    ta, tb = (open(os.path.join(d, n), "rb").read() for d in (a, b))
    assert ta[:ta.rindex(b'"timing":')] == tb[:tb.rindex(b'"timing":')], n
PYEOF
}
"$GNP" run --config short.json --threads 1 --out A --quiet --generations 6
"$GNP" run --config short.json --threads 2 --out B --quiet --generations 6
same_run A B
same_bytes A B
[[ $(wc -l <A/stats.csv) -eq 7 ]] || fail "expected 6 rows in stats.csv"
"$GNP" run --config short.json --threads 2 --out part --quiet --generations 3
"$GNP" resume part --generations 6 --threads 1 --quiet
cmp A/stats.csv part/stats.csv || fail "stats.csv differs after resume"
same_run A part --final-only
same_bytes A part --final-only
# Online learning: Q-values in the checkpoints are not all zero (q_init), and they change from
# one generation to the next for the elite, which is re-evaluated and keeps learning.
"$PY" - A/checkpoints <<'PYEOF' || fail "no learned Q-values in the checkpoints"
import json, os, sys
d = sys.argv[1]
names = sorted(n for n in os.listdir(d) if n.endswith(".json"))
def qs(name):
    doc = json.load(open(os.path.join(d, name)))
    # node [type, time_delay, subs], sub-node [function, param, q, connections]
    return {ind["id"]: [s[2] for n in ind["genome"]["nodes"] for s in n[2]]
            for ind in doc["population"]}
last = qs(names[-1])
nonzero = sum(1 for q in last.values() for v in q if v != 0.0)
assert nonzero > 100, nonzero
prev = qs(names[-2])
common = [i for i in last if i in prev]
assert common and any(last[i] != prev[i] for i in common), "elite Q-values did not change"
PYEOF
echo "gnp-rl: threads 1 and 2 identical, resume identical, Q-values learned"

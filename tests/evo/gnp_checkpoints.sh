#!/usr/bin/env bash
# GNP checkpoints: the compact genome encoding; checkpoints and best.json in the earlier keyed
# form still resume, evaluate and show; a bad genome in a checkpoint is named by individual and
# field: `eval` refuses it with exit 2, `resume` sets the checkpoint aside.
source "$(dirname "$0")/../cli/lib.bash"
"$PY" - "$SRC/configs/gnp-rl-pursuit.json" short.json <<'PYEOF'
import json, sys
c = json.load(open(sys.argv[1]))
c["population_size"] = 12
c["genome"]["params"]["nodes_per_function"] = 2
c["problem"]["params"]["episodes"] = 1
c["problem"]["params"]["episode"] = {"steps": 150}
vary = c["pipeline"][-1]["params"]
vary["elites"], vary["crossover_offspring"], vary["mutation_offspring"] = 1, 5, 6
c["checkpoint"] = {"keep_last": 10, "keep_every": 0, "coalesce": False}  # gen 3 is used
json.dump(c, open(sys.argv[2], "w"), indent=1)
PYEOF
"$GNP" run --config short.json --threads 2 --out ref --quiet --generations 4
"$GNP" run --config short.json --threads 2 --out old --quiet --generations 2

# Rewrites genomes (every checkpoint and best.json of a run) in the keyed form of earlier
# versions; checks on the way that the files hold the compact form.
"$PY" - old <<'PYEOF' || fail "could not rewrite the genomes in the keyed form"
import json, os, sys
def keyed(g):
    nodes = []
    for n in g["nodes"]:
        assert isinstance(n, list) and len(n) == 3, n
        subs = [{"function": s[0], "param": s[1], "q": s[2], "connections": s[3]} for s in n[2]]
        nodes.append({"type": n[0], "time_delay": n[1], "subs": subs})
    return {"nodes": nodes}
run = sys.argv[1]
for name in os.listdir(run + "/checkpoints"):
    path = os.path.join(run, "checkpoints", name)
    doc = json.load(open(path))
    for ind in doc["population"] + [doc["best"]]:
        ind["genome"] = keyed(ind["genome"])
    # Files of those versions had no checksum (format version 2).
    doc["version"] = 2
    doc.pop("content_sha256")
    json.dump(doc, open(path, "w"))
best = json.load(open(run + "/best.json"))
best["individual"]["genome"] = keyed(best["individual"]["genome"])
json.dump(best, open(run + "/best.json", "w"), indent=2)
PYEOF
"$GNP" show old/best.json >/dev/null || fail "gnp show does not read a keyed best.json"
"$GNP" eval old --top 2 --scenario centre --json >old_eval.json ||
  fail "gnp eval --top does not read a keyed checkpoint"
[[ $("$PY" -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["rows"]))' old_eval.json) == 2 ]] ||
  fail "gnp eval --top 2 did not give 2 rows"
"$GNP" resume old --generations 4 --threads 1 --quiet
same_run ref old --final-only

# A bad genome in the only checkpoint: eval refuses it naming the individual's field; resume sets
# it aside naming the field.
corrupt() {
  cp -r ref "$1"
  find "$1/checkpoints" -name 'gen-*.json' ! -name gen-000003.json -delete
  "$PY" - "$1/checkpoints/gen-000003.json" "$2" <<'PYEOF'
import json, sys
path, how = sys.argv[1], sys.argv[2]
doc = json.load(open(path))
# Written by hand, as a version without checksums would (format version 2); the checksum of
# version 3 is tested in tests/cli/checkpoint_refusals.sh.
doc["version"] = 2
doc.pop("content_sha256")
sub = doc["population"][5]["genome"]["nodes"][3][2][1]
if how == "q":
    sub[2] = "x"
else:
    sub[3][0] = 3
json.dump(doc, open(path, "w"))
PYEOF
}
corrupt bad_q q
# Resume sets the checkpoint aside naming the field and, with no other one left, starts the run
# again from generation 0.
out=$("$GNP" resume bad_q --generations 6 --quiet 2>&1) || fail "resume past a bad genome failed: $out"
[[ $out == *"population[5].genome.nodes[3].subs[1].q: must be a number"* ]] ||
  fail "the bad field was not named: $out"
[[ $out == *"starting the run again from generation 0"* && -f bad_q/checkpoints/gen-000003.json.corrupt ]] ||
  fail "the bad checkpoint was not set aside, or the run not started again: $out"
corrupt bad_loop loop
expect_bad_input "nodes[3].subs[1].connections[0]: a node may not connect to itself" \
  "$GNP" eval bad_loop --top 1 --scenario centre
echo "gnp checkpoints: compact, keyed form still read, bad genomes refused"

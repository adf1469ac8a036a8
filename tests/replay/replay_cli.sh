#!/usr/bin/env bash
# `gnp replay` from the command line: traces from `gnp sim --trace` and from its own shortcuts
# become pages; bad traces and bad flags exit 2 with one line naming the file and the field.
source "$(dirname "$0")/../cli/lib.bash"
"$GNP" sim --controller flc-pursuit --scenario close-to-wall-2 --steps 240 --episodes 2 \
  --trace sim.json >/dev/null
"$GNP" replay sim.json --out sim.html >/dev/null
"$PY" - sim.html <<'PY' || fail "the page of a gnp sim trace is wrong"
import json, sys
page = open(sys.argv[1]).read()
start = page.index('id="gnp-replay-data">') + len('id="gnp-replay-data">')
data = json.loads(page[start:page.index("</script>", start)])
assert data["title"] == "gnp replay: flc-pursuit on close-to-wall-2", data["title"]
assert [len(e["x"]) for e in data["episodes"]] == [241, 241]
assert all(e["metrics"]["steps"] == 240 for e in data["episodes"])
assert data["episodes"][0]["acts"] and data["episodes"][0]["act"][1] >= 0  # the fired rule
assert data["graph"] is None
PY

# Shortcut: a registered controller, recorded and replayed in one go.
"$GNP" replay --controller fuzzy-rl-multi --scenario centre --steps 100 --out c.html >/dev/null
[[ -s c.html ]] || fail "no page from --controller"

# Bad traces name the file and the field.
"$PY" - sim.json <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
bad = dict(t); bad["version"] = 9; json.dump(bad, open("version.json", "w"))
bad = json.loads(json.dumps(t)); bad["records"][3]["robot"]["x_m"] = "far"; json.dump(bad, open("field.json", "w"))
bad = json.loads(json.dumps(t)); del bad["records"][5]; json.dump(bad, open("gap.json", "w"))
bad = json.loads(json.dumps(t)); bad["records"][2]["nodes"] = [4]; json.dump(bad, open("nodes.json", "w"))
PY
expect_bad_input "version.json: version: must be 1 to 2, got 9" "$GNP" replay version.json
expect_bad_input "field.json: records[3].robot.x_m: must be a number, got \"far\"" "$GNP" replay field.json
expect_bad_input "gap.json: records[5].step: expected step 5, got 6" "$GNP" replay gap.json
expect_bad_input "nodes.json: records[2].nodes: the trace has node indices but no controller.graph" \
  "$GNP" replay nodes.json
printf '{"format": "gnp-sim-trace", ' >cut.json
expect_bad_input "cut.json" "$GNP" replay cut.json
expect_bad_input "missing.json: cannot open" "$GNP" replay missing.json
expect_bad_input "--scenario: records new episodes" "$GNP" replay sim.json --scenario centre
expect_bad_input "--scenario: is required" "$GNP" replay --controller flc-pursuit
expect_bad_input "--controller: give exactly one of" "$GNP" replay --controller flc-pursuit \
  --model m.json --scenario centre
expect_bad_input "--controller" "$GNP" replay --controller no-such --scenario centre
expect_bad_input "--trace: a replay's trace is JSON" "$GNP" replay --controller flc-pursuit \
  --scenario centre --trace t.csv
expect_bad_input "not a run directory" "$GNP" replay --run nowhere --scenario centre
expect_bad_input "page.html" "$GNP" replay sim.json --out no/such/dir/page.html
echo "replay command line: ok"

#!/usr/bin/env bash
# A replay page in headless Chromium: an evolved GNP individual is recorded on close-to-wall-1,
# the timeline is moved to two steps, and the drawn robot (position, heading) and the
# highlighted graph node must match the trace there; the page must make no network request.
# Chromium, ChromeDriver and Selenium come from scripts/deps.sh test.
source "$(dirname "$0")/../cli/lib.bash"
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
"$GNP" replay --run run --scenario close-to-wall-1 --steps 600 --trace trace.json --out page.html \
  >replay.out
[[ $(cat replay.out) == *"(600 steps) written to page.html"* ]] || fail "unexpected output: $(cat replay.out)"
# The page of a trace file is the page of the recording that wrote it.
"$GNP" replay trace.json >/dev/null
cmp -s page.html trace.html || fail "the replay of trace.json differs from the recorded page"
"$PY" "$SRC/tests/replay/replay_browser.py" "$SRC" page.html trace.json 137 411
echo "replay in a browser: ok"

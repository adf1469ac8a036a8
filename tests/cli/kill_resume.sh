#!/usr/bin/env bash
# kill -9 at 20 moments spread over a run (the first two before its first checkpoint), with
# coalesced checkpoints (the default) and every third:
# each time the run is resumed (killed before its first checkpoint, `gnp resume` starts it again
# in place) and ends with the same stats.csv and final checkpoint as the uninterrupted run. The
# moments come from a fixed sequence, so a failure can be repeated.
source "$(dirname "$0")/lib.bash"
generations=40
kills=20
if [[ ${GNP_TEST_PROFILE:-} == sanitize ]]; then kills=6; fi
"$PY" - "$SRC/configs/rastrigin.json" "$generations" >slow.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["population_size"] = 40
c["problem"] = {"id": "rastrigin", "params": {"cost_iterations": 3000}}
c["stop"] = {"generations": int(sys.argv[2])}
# Coalesced writes as often as the writer keeps up (min_interval 0), so that kills fall between
# many checkpoints of the run, not only its first and last.
c["checkpoint"] = {"keep_last": 3, "keep_every": 0, "min_interval": 0}
print(json.dumps(c))
PY
# One reference per policy: the config (checkpoint.every included) is part of every checkpoint.
start=$(date +%s%N)
"$GNP" run --config slow.json --threads 2 --out ref1 --quiet --checkpoint-every 1
run_ns=$(($(date +%s%N) - start))
"$GNP" run --config slow.json --threads 2 --out ref3 --quiet --checkpoint-every 3

RANDOM=17
for k in $(seq 1 "$kills"); do
  every=1
  ((k % 2 == 0)) && every=3
  rm -rf cut
  "$GNP" run --config slow.json --threads 2 --out cut --quiet --checkpoint-every "$every" \
    2>/dev/null &
  pid=$!
  # A moment in [0, run time) from the fixed sequence; the first two kills come at once and
  # after 20 ms, before the run has written anything or its first checkpoint.
  moment=$(awk -v r="$RANDOM" -v t="$run_ns" 'BEGIN { printf "%.3f", r / 32768 * t / 1e9 }')
  ((k == 1)) && moment=0
  ((k == 2)) && moment=0.02
  sleep "$moment"
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  newest=$(ls cut/checkpoints 2>/dev/null | grep '^gen-' | tail -n 1 || true)
  if [[ ! -f cut/config.json ]]; then
    # Killed before the run directory held a config: nothing of it to continue.
    rm -rf cut
    "$GNP" run --config slow.json --threads 1 --out cut --quiet --checkpoint-every "$every"
    newest="(no config.json)"
  else
    # Killed before its first checkpoint, resume starts the run again in place.
    "$GNP" resume cut --threads 1 --quiet 2>/dev/null
    [[ -n $newest ]] || newest="(none)"
  fi
  same_run "ref$every" cut --final-only
  echo "kill $k (every $every): newest checkpoint $newest; finished run identical"
done

#!/usr/bin/env bash
# One process at a time in a run directory: a second run, resume or compare of it exits 2 at
# once naming the holder; the lock of a killed process is taken over. No dead ends: a run killed
# before its first checkpoint (or with every checkpoint unreadable) starts again from generation
# 0 on `gnp resume`, and ends as the uninterrupted run; temporary files a failed write left are
# removed.
source "$(dirname "$0")/lib.bash"
"$PY" - "$SRC/configs/rastrigin.json" >slow.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["population_size"] = 20
c["problem"] = {"id": "rastrigin", "params": {"cost_iterations": 20000}}
c["stop"] = {"generations": 100000}
c["checkpoint"] = {"keep_last": 3, "keep_every": 0, "coalesce": False}  # gen 1 is waited for
print(json.dumps(c))
PY
"$GNP" run --config slow.json --threads 1 --out held --quiet &
holder=$!
for _ in $(seq 1 200); do
  [[ -f held/checkpoints/gen-000001.json ]] && break
  sleep 0.05
done
[[ -f held/checkpoints/gen-000001.json ]] || fail "the run made no checkpoint"
expect_bad_input "held: is in use by process $holder (gnp run --out held)" \
  "$GNP" resume held --quiet
expect_bad_input "held: is in use by process $holder" "$GNP" run --config slow.json --out held
kill -9 "$holder"
wait "$holder" 2>/dev/null || true
# The dead holder's lock is taken over: the run continues to two generations past its newest
# checkpoint.
newest=$(ls held/checkpoints | grep '^gen-' | tail -n 1)
newest=$((10#${newest:4:6}))
"$GNP" resume held --quiet --generations $((newest + 3))
[[ $(tail -n 1 held/stats.csv | cut -d, -f1) == $((newest + 2)) ]] ||
  fail "resume after the holder died did not continue: $(tail -n 1 held/stats.csv)"
echo "lock: refused while held, taken over after kill -9 (continued from generation $newest)"

# A compare report is locked the same way.
"$PY" - <<'PY' >suite.json
import json
print(json.dumps({"seeds": 1, "scoring": {"problem_of": "configs/gnp-frl.json"},
                  "methods": [{"name": "pursue", "kind": "controller", "controller": "pursue"}]}))
PY
mkdir -p report
"$PY" - report/lock <<'PY' &
import fcntl, sys, time
f = open(sys.argv[1], "w")
fcntl.flock(f, fcntl.LOCK_EX)
f.write("process 1 (gnp compare --out report)\n")
f.flush()
time.sleep(30)
PY
py=$!
sleep 0.5
(cd "$SRC" && expect_bad_input "report: is in use by process 1 (gnp compare --out report)" \
  "$GNP" compare --config "$WORK/suite.json" --out "$WORK/report" --quick --quiet) ||
  fail "a held compare report was not refused"
kill "$py"
wait "$py" 2>/dev/null || true

# Killed before its first checkpoint: config.json and stats.csv only. Resume starts again.
"$PY" - "$SRC/configs/rastrigin.json" >short.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["population_size"] = 30
c["stop"] = {"generations": 6}
c["checkpoint"] = {"keep_last": 10, "keep_every": 0}
print(json.dumps(c))
PY
"$GNP" run --config short.json --out ref --quiet
"$GNP" run --config short.json --out early --quiet
rm -f early/checkpoints/gen-*.json early/best.json
head -c 100 early/stats.csv >early/stats.tmp && mv early/stats.tmp early/stats.csv
out=$("$GNP" resume early 2>&1) || fail "resume without a checkpoint failed: $out"
[[ $out == *"holds no valid checkpoint; starting the run again from generation 0"* ]] ||
  fail "no message about starting again: $out"
same_run ref early

# Every checkpoint unreadable: set aside, then the same.
"$GNP" run --config short.json --out broken --quiet
for f in broken/checkpoints/gen-*.json; do printf '{"trunc' >"$f"; done
"$GNP" resume broken --quiet 2>/dev/null || fail "resume with only corrupt checkpoints failed"
ls broken/checkpoints/*.corrupt >/dev/null || fail "corrupt checkpoints were not kept aside"
same_run ref broken

# A temporary file a failed write left behind is removed before the run writes again.
"$GNP" run --config short.json --out tmpfile --quiet --generations 3
printf 'partial' >tmpfile/checkpoints/.gen-000003.json.tmp
printf 'partial' >tmpfile/.stats.csv.tmp
"$GNP" resume tmpfile --quiet --generations 6
[[ ! -e tmpfile/checkpoints/.gen-000003.json.tmp && ! -e tmpfile/.stats.csv.tmp ]] ||
  fail "leftover temporary files were kept"
same_run ref tmpfile --final-only
echo "run directories: locked, no dead ends, leftovers removed"

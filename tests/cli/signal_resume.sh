#!/usr/bin/env bash
# SIGINT (and SIGTERM) finish the generation, checkpoint, exit 130 (143), and the resumed run
# ends with the same bytes as an uninterrupted one.
source "$(dirname "$0")/lib.bash"
"$PY" - "$SRC/configs/rastrigin.json" >slow.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["population_size"] = 40
c["problem"] = {"id": "rastrigin", "params": {"cost_iterations": 4000}}
c["stop"] = {"generations": 30}
c["checkpoint"] = {"keep_last": 50, "keep_every": 0, "coalesce": False}  # gen 3 is waited for
print(json.dumps(c))
PY
"$GNP" run --config slow.json --threads 2 --out ref --quiet

for sig in INT TERM; do
  rm -rf cut
  "$GNP" run --config slow.json --threads 2 --out cut --quiet 2>err.txt &
  pid=$!
  for _ in $(seq 1 600); do
    [[ -f cut/checkpoints/gen-000003.json ]] && break
    sleep 0.05
  done
  kill -s "$sig" "$pid"
  status=0
  wait "$pid" || status=$?
  want=130
  [[ $sig == TERM ]] && want=143
  [[ $status -eq $want ]] || fail "SIG$sig: expected exit $want, got $status ($(cat err.txt))"
  grep -q "gnp resume cut" err.txt || fail "SIG$sig: no resume hint in: $(cat err.txt)"
  last=$(ls cut/checkpoints | tail -n 1)
  [[ $last != gen-000029.json ]] || fail "SIG$sig arrived too late to test anything"
  "$PY" -c 'import json,sys; json.load(open(sys.argv[1]))' "cut/checkpoints/$last" ||
    fail "SIG$sig: newest checkpoint is not valid JSON"
  "$GNP" resume cut --threads 1 --quiet
  same_run ref cut
  echo "SIG$sig: exit $status after $last; resumed run identical"
done

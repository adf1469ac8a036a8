# Helpers of the island command-line tests (after ../cli/lib.bash).

# A small island config on rastrigin: $1 generations, $2 extra python statements on `c`.
island_config() {
  "$PY" - "$SRC/configs/rastrigin.json" "$1" "${2:-}" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["population_size"] = 24
c["stop"] = {"generations": int(sys.argv[2])}
c["checkpoint"] = {"keep_last": 100, "keep_every": 0}
c["islands"] = {"count": 2, "migration_interval": 3, "migrants": 2, "topology": "ring"}
exec(sys.argv[3])
print(json.dumps(c))
PY
}

# Every byte of two island runs but timing: merged and per-island stats, manifests, checkpoints
# (with --final-only, only each island's newest checkpoint: a resumed run's older ones hold the
# shorter stop.generations it was started with).
same_islands() {  # RUN_A RUN_B ISLANDS [--final-only]
  cmp "$1/stats.csv" "$2/stats.csv" || fail "merged stats.csv differs between $1 and $2"
  cmp "$1/best.json" "$2/best.json" || fail "best.json differs between $1 and $2"
  local i m n=0
  for ((i = 0; i < $3; i++)); do same_run "$1/island-$i" "$2/island-$i" ${4:-}; done
  for m in "$1"/checkpoints/manifest-*.json; do
    cmp "$m" "$2/checkpoints/${m##*/}" || fail "${m##*/} differs between $1 and $2"
    n=$((n + 1))
  done
  ((n > 0)) || fail "no manifests in $1"
}

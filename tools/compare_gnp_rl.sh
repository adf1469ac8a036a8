#!/usr/bin/env bash
# GNP-RL (configs/gnp-rl-pursuit.json) against plain GNP (configs/gnp-pursuit.json) at the same
# evaluation budget: each method evolved from seeds 1..5, then the best of each run's final
# checkpoint tested on the held-out test set with learning off. Writes the per-seed rows, the
# summary (mean and sample standard deviation per method) and the exact commands as JSON.
#
# usage: tools/compare_gnp_rl.sh [GNP_BINARY] [WORK_DIR] [RESULT_JSON]
#   defaults: build/perf/bin/gnp, /tmp/cmp, bench/results/gnp_vs_gnp_rl.json
# Environment: SEEDS (default "1 2 3 4 5"), THREADS (default 2). Runs are sequential; an
# existing WORK_DIR/NAME-S run directory is replaced.
set -euo pipefail
cd "$(dirname "$0")/.."
GNP=${1:-build/perf/bin/gnp}
WORK=${2:-/tmp/cmp}
RESULT=${3:-bench/results/gnp_vs_gnp_rl.json}
SEEDS=${SEEDS:-1 2 3 4 5}
THREADS=${THREADS:-2}
PY=/usr/bin/python3
[[ -x $PY ]] || PY=python3
declare -A CONFIG=([gnp]=configs/gnp-pursuit.json [gnp-rl]=configs/gnp-rl-pursuit.json)
METHODS=(gnp gnp-rl)

# Same population, generations and episodes, so the same number of evaluations and control steps.
"$PY" - "${CONFIG[gnp]}" "${CONFIG[gnp-rl]}" <<'PYEOF'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
def budget(c):
    p = c["problem"]["params"]
    return (c["population_size"], c["stop"]["generations"], p["episodes"], p["episode"]["steps"])
assert budget(a) == budget(b), f"different budgets: {budget(a)} vs {budget(b)}"
PYEOF

mkdir -p "$WORK"
COMMANDS=$WORK/commands.txt
: >"$COMMANDS"
run() {
  printf '%s\n' "$*" >>"$COMMANDS"
  "$@"
}
for m in "${METHODS[@]}"; do
  for s in $SEEDS; do
    rm -rf "$WORK/$m-$s"
    echo "== $m seed $s" >&2
    run "$GNP" run --config "${CONFIG[$m]}" --seed "$s" --out "$WORK/$m-$s" --threads "$THREADS" --quiet
    run "$GNP" eval "$WORK/$m-$s" --top 1 --scenario test-set --json >"$WORK/$m-$s/test_top1.json"
  done
done

"$PY" - "$WORK" "$RESULT" "$GNP" "$THREADS" "$COMMANDS" "${CONFIG[gnp]}" "${CONFIG[gnp-rl]}" $SEEDS <<'PYEOF'
import csv, hashlib, json, os, platform, statistics, subprocess, sys
work, result, gnp, threads, commands, cfg_gnp, cfg_rl = sys.argv[1:8]
seeds = [int(s) for s in sys.argv[8:]]
configs = {"gnp": cfg_gnp, "gnp-rl": cfg_rl}
rows = []
for method in ("gnp", "gnp-rl"):
    for s in seeds:
        d = os.path.join(work, f"{method}-{s}")
        with open(os.path.join(d, "stats.csv")) as f:
            stats = list(csv.DictReader(f))
        last = stats[-1]
        test = json.load(open(os.path.join(d, "test_top1.json")))
        top = test["rows"][0]
        rows.append({
            "method": method, "seed": s,
            "generations": len(stats), "evaluations": int(last["evaluations"]),
            "final_generation_best_fitness": float(last["best"]),
            "final_generation_mean_fitness": float(last["mean"]),
            "test_individual_id": top["id"],
            "test_episodes": test["episodes"],
            "test_steps_per_episode": top["metrics"]["steps"],
            "test_fitness": top["test_fitness"],
            "test_mean_abs_ball_angle_deg": top["metrics"]["mean_abs_ball_angle_deg"],
            "test_balls_reached": top["metrics"]["balls_reached"],
        })
keys = ["final_generation_best_fitness", "final_generation_mean_fitness",
        "test_fitness", "test_mean_abs_ball_angle_deg", "test_balls_reached"]
summary = {}
for method in ("gnp", "gnp-rl"):
    mine = [r for r in rows if r["method"] == method]
    summary[method] = {"runs": len(mine), "evaluations_per_run": mine[0]["evaluations"]}
    for k in keys:
        v = [r[k] for r in mine]
        summary[method][k] = {"mean": statistics.mean(v),
                              "sd": statistics.stdev(v) if len(v) > 1 else None}
def sha(f):
    return hashlib.sha256(open(f, "rb").read()).hexdigest()
out = {
    "what": "GNP-RL vs plain GNP ball pursuit at an equal evaluation budget; best of each run's "
            "final checkpoint tested with learning off on the held-out test set",
    "notes": {
        "final_generation_best_fitness": "the `best` column of the last row of stats.csv: the "
            "fittest individual of the last generation on that generation's training episodes "
            "(the soccer problem draws new episodes every generation and re-evaluates everyone, "
            "so `best_so_far` is the same number)",
        "test": "gnp eval RUN --top 1 --scenario test-set --json: rows[0], the fittest of the "
                "final checkpoint, tested with learning off and epsilon 0 on the 20 held-out "
                "starts; metrics are means over the episodes (balls_reached per episode, "
                "mean_abs_ball_angle_deg over all steps)",
        "sd": "sample standard deviation (n - 1)",
    },
    "configs": {m: {"file": f, "sha256": sha(f)} for m, f in configs.items()},
    "seeds": seeds, "threads": int(threads),
    "machine": {"cpu_count": os.cpu_count(), "platform": platform.platform()},
    "git_commit": subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True,
                                 text=True).stdout.strip(),
    "commands": [l.rstrip("\n") for l in open(commands)],
    "rows": rows,
    "summary": summary,
}
os.makedirs(os.path.dirname(result) or ".", exist_ok=True)
with open(result, "w") as f:
    json.dump(out, f, indent=2)
    f.write("\n")
print(f"{'':32s}" + "".join(f"{m:>26s}" for m in ("gnp", "gnp-rl")))
for k in keys:
    cells = []
    for m in ("gnp", "gnp-rl"):
        x = summary[m][k]
        cells.append(f"{x['mean']:.4f} +- {x['sd']:.4f}" if x["sd"] is not None else f"{x['mean']:.4f}")
    print(f"{k:32s}" + "".join(f"{c:>26s}" for c in cells))
print(f"wrote {result}")
PYEOF

#!/usr/bin/env bash
# Generation throughput of gnp beside pagmo2's sga and a DEAP loop, on the cheap workload of
# configs/rastrigin.json (Rastrigin-10, population 100, SBX eta 15 p 0.9, polynomial mutation
# eta 20, tournament 3; the same settings in pagmo_sga.cpp and deap_ga.py), one thread, medians
# of 3. gnp runs with its run folder on disk: with the config's checkpoint policy as shipped
# (coalesced writes, every 10th generation kept and so always written), the same without the
# kept history (keep_every 0: coalesced writes only), with --checkpoint-wait
# (every generation written, the loop waiting for each write) and with --checkpoint-every 1000;
# its time is the whole command (start-up and the final checkpoint included), pagmo2's and
# DEAP's only their loops. Then the same GA with a fitness of about 100 microseconds
# (rastrigin.cost_iterations 1000 in gnp, the same repetition in pagmo_sga.cpp): gnp on 1 and
# 2 threads against pagmo2's sga, which evaluates serially.
#
# Installs libpagmo-dev and python3-deap from Debian when they are missing (scripts/deps.sh
# peers). Writes bench/results/peers.json.
# Usage: bash bench/peers/run.sh [GNP_BINARY]   (default build/release/bin/gnp, built if missing)
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/deps.sh peers
gnp=${1:-build/release/bin/gnp}
if [[ ! -x $gnp ]]; then
  scripts/deps.sh build
  cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DGNP_UNITY_BUILD=ON >/dev/null
  cmake --build build/release --target gnp
fi
out=build/peers
mkdir -p "$out"
g++ -O2 -std=c++20 bench/peers/pagmo_sga.cpp -o "$out/pagmo_sga" -lpagmo -lboost_serialization \
  -ltbb -pthread
work=$(mktemp -d "${TMPDIR:-/tmp}/gnp-peers.XXXXXX")
trap 'rm -rf "$work"' EXIT

# The same GA with no keep_every history: only the coalesced newest checkpoints.
/usr/bin/python3 - configs/rastrigin.json >"$work/rastrigin-keep0.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["checkpoint"]["keep_every"] = 0
print(json.dumps(c))
PY

# The same GA with a fitness of about 100 microseconds: rastrigin.cost_iterations repeats the
# function (about 0.1 microseconds each here).
cost=1000
/usr/bin/python3 - configs/rastrigin.json "$cost" >"$work/rastrigin-cost.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["problem"] = {"id": "rastrigin", "params": {"cost_iterations": int(sys.argv[2])}}
print(json.dumps(c))
PY

gnp_run() {  # label generations config threads extra-args...
  local label=$1 generations=$2 config=$3 threads=$4
  shift 4
  local dir=$work/$label
  rm -rf "$dir"
  local t0 t1
  t0=$(date +%s%N)
  "$gnp" run --config "$config" --generations "$generations" --threads "$threads" --quiet \
    --out "$dir" "$@"
  t1=$(date +%s%N)
  local evaluations
  evaluations=$(tail -n 1 "$dir/stats.csv" | cut -d, -f2)
  echo "{\"generations\": $generations, \"evaluations\": $evaluations, \"seconds\": $(((t1 - t0) / 1000))e-6}"
}

{
  for rep in 1 2 3; do
    echo "gnp_default $(gnp_run default 30000 configs/rastrigin.json 1)"
    echo "gnp_keep_every_0 $(gnp_run keep0 30000 "$work/rastrigin-keep0.json" 1)"
    echo "gnp_wait_every_1 $(gnp_run wait1 3000 configs/rastrigin.json 1 --checkpoint-wait)"
    echo "gnp_every_1000 $(gnp_run every1000 30000 configs/rastrigin.json 1 --checkpoint-every 1000)"
    echo "pagmo2_sga $("$out/pagmo_sga" 30000 "$rep")"
    # About 100 us per evaluation: gnp on 1 and 2 threads, pagmo2's sga (which evaluates
    # serially).
    echo "gnp_cost_1_thread $(gnp_run cost1 1000 "$work/rastrigin-cost.json" 1)"
    echo "gnp_cost_2_threads $(gnp_run cost2 1000 "$work/rastrigin-cost.json" 2)"
    echo "pagmo2_sga_cost $("$out/pagmo_sga" 1000 "$rep" "$cost")"
    echo "deap $(/usr/bin/python3 bench/peers/deap_ga.py 300 "$rep")"
  done
} >"$work/rows.txt"

/usr/bin/python3 - "$work/rows.txt" bench/results/peers.json <<'PY'
import json, statistics, subprocess, sys
rows = {}
for line in open(sys.argv[1]):
    name, doc = line.split(" ", 1)
    rows.setdefault(name, []).append(json.loads(doc))
def version(pkg):
    return subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg], capture_output=True,
                          text=True).stdout
result = {
    "workload": "configs/rastrigin.json: Rastrigin-10, population 100, SBX eta 15 p 0.9, "
                "polynomial mutation eta 20, tournament 3; 1 thread; medians of 3",
    "peers": {"libpagmo-dev": version("libpagmo-dev"), "python3-deap": version("python3-deap")},
    "rows": {},
}
for name, runs in rows.items():
    rates = [r["evaluations"] / r["seconds"] for r in runs]
    result["rows"][name] = {"generations": runs[0]["generations"],
                            "evaluations": runs[0]["evaluations"],
                            "evaluations_per_second": statistics.median(rates),
                            "runs": runs}
rate = {k: v["evaluations_per_second"] for k, v in result["rows"].items()}
result["ratios"] = {
    f"{g} / {peer}": rate[g] / rate[peer]
    for g in ("gnp_default", "gnp_keep_every_0", "gnp_wait_every_1", "gnp_every_1000")
    for peer in ("pagmo2_sga", "deap")
}
result["ratios"].update({
    "gnp_cost_2_threads / gnp_cost_1_thread": rate["gnp_cost_2_threads"] / rate["gnp_cost_1_thread"],
    "gnp_cost_2_threads / pagmo2_sga_cost": rate["gnp_cost_2_threads"] / rate["pagmo2_sga_cost"],
    "gnp_cost_1_thread / pagmo2_sga_cost": rate["gnp_cost_1_thread"] / rate["pagmo2_sga_cost"],
})
json.dump(result, open(sys.argv[2], "w"), indent=2)
for k, v in rate.items():
    print(f"{k:16s} {v:12.0f} evaluations/s")
for k, v in result["ratios"].items():
    print(f"{k:28s} {v:.3f}")
PY

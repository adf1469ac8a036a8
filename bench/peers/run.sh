#!/usr/bin/env bash
# Generation throughput of gnp beside pagmo2's sga and a DEAP loop, on the cheap workload of
# configs/rastrigin.json (Rastrigin-10, population 100, SBX eta 15 p 0.9, polynomial mutation
# eta 20, tournament 3; the same settings in pagmo_sga.cpp and deap_ga.py), one thread, medians
# of 3. gnp runs with its run folder on disk, with the default checkpoint policy (every
# generation) and with --checkpoint-every 1000; its time is the whole command (start-up and the
# final checkpoint included), pagmo2's and DEAP's only their loops.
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
g++ -O2 -std=c++17 bench/peers/pagmo_sga.cpp -o "$out/pagmo_sga" -lpagmo -lboost_serialization \
  -ltbb -pthread
work=$(mktemp -d "${TMPDIR:-/tmp}/gnp-peers.XXXXXX")
trap 'rm -rf "$work"' EXIT

gnp_run() {  # label generations extra-args...
  local label=$1 generations=$2
  shift 2
  local dir=$work/$label
  rm -rf "$dir"
  local t0 t1
  t0=$(date +%s%N)
  "$gnp" run --config configs/rastrigin.json --generations "$generations" --threads 1 --quiet \
    --out "$dir" "$@"
  t1=$(date +%s%N)
  local evaluations
  evaluations=$(tail -n 1 "$dir/stats.csv" | cut -d, -f2)
  echo "{\"generations\": $generations, \"evaluations\": $evaluations, \"seconds\": $(((t1 - t0) / 1000))e-6}"
}

{
  for rep in 1 2 3; do
    echo "gnp_every_1 $(gnp_run every1 3000)"
    echo "gnp_every_1000 $(gnp_run every1000 30000 --checkpoint-every 1000)"
    echo "pagmo2_sga $("$out/pagmo_sga" 30000 "$rep")"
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
    "gnp_every_1 / pagmo2_sga": rate["gnp_every_1"] / rate["pagmo2_sga"],
    "gnp_every_1000 / pagmo2_sga": rate["gnp_every_1000"] / rate["pagmo2_sga"],
    "gnp_every_1 / deap": rate["gnp_every_1"] / rate["deap"],
    "gnp_every_1000 / deap": rate["gnp_every_1000"] / rate["deap"],
}
json.dump(result, open(sys.argv[2], "w"), indent=2)
for k, v in rate.items():
    print(f"{k:16s} {v:12.0f} evaluations/s")
for k, v in result["ratios"].items():
    print(f"{k:28s} {v:.3f}")
PY

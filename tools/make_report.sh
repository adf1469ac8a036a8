#!/usr/bin/env bash
# Regenerates report/ and the README's Results tables: the full compare suite (it resumes, so
# method-seeds already done with the same inputs are kept), its figures, then the measured
# tables copied into README.md between its results markers.
#   bash tools/make_report.sh [extra gnp compare flags, e.g. --seeds 3]
# GNP (default build/release/bin/gnp, built when missing) and THREADS (default 0: all cores)
# may be set in the environment.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${GNP:-build/release/bin/gnp}
if [[ ! -x $B ]]; then
  bash scripts/deps.sh build
  cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build build/release
fi
"$B" compare --config configs/compare.json --out report --threads "${THREADS:-0}" "$@"
/usr/bin/python3 tools/plot_report.py report --gnp "$B"
/usr/bin/python3 tools/readme_results.py report/README.md README.md
echo "report/ and the README's Results tables are up to date"

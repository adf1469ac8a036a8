#!/usr/bin/env bash
# Regenerates report/ and the README's Results tables: the full compare suite (it resumes, so
# method-seeds already done with the same inputs are kept), its figures, then the measured
# tables copied into README.md between its results markers.
#   bash tools/make_report.sh [extra gnp compare flags, e.g. --seeds 3]
# GNP (default build/release/bin/gnp, built when missing) and THREADS (default 0: all cores)
# may be set in the environment.
#
# What the tables and figures need is committed (report/.gitignore says what is not: the
# per-method-seed runs, models, curves and traces, regenerated here). On a fresh clone this
# therefore makes every method-seed again, about an hour on two cores.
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
# Hill-climbing against none at an equal budget, with the stage's tallies.
/usr/bin/python3 tools/hc_budget.py report --json report/hill_climbing.json
/usr/bin/python3 tools/readme_results.py report/README.md README.md

# The committed part of report/ must stay small: everything git would keep there.
bytes=$( (git ls-files report; git ls-files --others --exclude-standard report) | sort -u |
  while read -r f; do [[ -f $f ]] && stat -c %s "$f"; done | awk '{s += $1} END {print s + 0}')
echo "report/: $((bytes / 1024)) KiB to commit (limit 10 MiB)"
if ((bytes > 10 * 1024 * 1024)); then
  echo "make_report: the committed part of report/ exceeds 10 MiB; extend report/.gitignore" >&2
  exit 1
fi
echo "report/ and the README's Results tables are up to date"

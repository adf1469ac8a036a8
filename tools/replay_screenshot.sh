#!/usr/bin/env bash
# The README's replay screenshot: the best individual of a flagship run replayed on
# close-to-wall-1, drawn by headless Chromium (tools/replay_browser.py).
#
#   bash tools/replay_screenshot.sh [RUN_DIR] [STEP]
#
# RUN_DIR defaults to runs/flagship; when it holds no run, the flagship (the default experiment
# of `gnp run`, configs/gnp-frl.json) is run into it first. The page is written beside the run
# (RUN_DIR/replay-close-to-wall-1.html) and the screenshot of STEP (default 240) to
# docs/replay-flagship.png. GNP names the binary (default build/release/bin/gnp).
set -euo pipefail
cd "$(dirname "$0")/.."
GNP=${GNP:-build/release/bin/gnp}
run=${1:-runs/flagship}
step=${2:-240}
PY=/usr/bin/python3
[[ -x $PY ]] || PY=python3
if [[ ! -f $run/config.json ]]; then
  "$GNP" run --out "$run" --threads "$(nproc)"
fi
page=$run/replay-close-to-wall-1.html
"$GNP" replay --run "$run" --scenario close-to-wall-1 --out "$page"
"$PY" tools/replay_browser.py screenshot "$page" docs/replay-flagship.png --step "$step"

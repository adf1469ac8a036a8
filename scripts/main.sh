#!/usr/bin/env bash
# Builds gnp (Release) and runs the main job: the flagship experiment from the embedded default
# config. Extra arguments go to `gnp run` (for example --threads 2 --out runs/mine).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh build
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DGNP_BUILD_TESTS=OFF \
  -DGNP_BUILD_BENCH=OFF -DGNP_UNITY_BUILD=ON "${launcher[@]}" >/dev/null
cmake --build build/release --target gnp
# A run directory of its own unless the arguments name one.
for arg in "$@"; do
  [[ $arg == --out || $arg == --out=* ]] && exec build/release/bin/gnp run "$@"
done
exec build/release/bin/gnp run --out "runs/flagship-$(date +%Y%m%d-%H%M%S)" "$@"

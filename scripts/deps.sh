#!/usr/bin/env bash
# Installs the Debian packages gnp needs, only those that are missing. Idempotent.
# Usage: scripts/deps.sh build|test|peers
set -euo pipefail

build_packages=(cmake g++ ninja-build pkg-config libeigen3-dev libtbb-dev nlohmann-json3-dev
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libboost-dev libmuparser-dev)
# fuzzylite is the test and benchmark oracle only; clang-format checks the sources; Open MPI
# builds and runs the MPI island transport (the main build does not need it); matplotlib draws
# the report figures in the quick experiment-suite test; SciPy gives the reference values the
# hypothesis tests of compare/ are checked against; Chromium with its driver and Selenium open
# `gnp replay` pages in the browser test (tests/replay/replay_browser.sh); clang and its runtime
# libraries (libFuzzer and the sanitizers, only recommended by clang) build the fuzz targets
# (scripts/fuzz.sh).
test_packages=(fuzzylite libfuzzylite-dev clang-format python3 libopenmpi-dev openmpi-bin
  python3-matplotlib python3-scipy chromium chromium-driver python3-selenium clang libclang-rt-dev)

# The peer libraries of the throughput comparison (bench/peers/run.sh), only when asked.
peers_packages=(g++ python3 libpagmo-dev python3-deap)

wanted=("${build_packages[@]}")
if [[ ${1:-build} == test ]]; then wanted+=("${test_packages[@]}"); fi
if [[ ${1:-build} == peers ]]; then wanted=("${peers_packages[@]}"); fi

missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if ((${#missing[@]} == 0)); then exit 0; fi

echo "installing: ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, docs/fuzzing.md) with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, replays the inputs kept under fuzz/regressions/TARGET/, then fuzzes
# every target for SECONDS (default 30), two processes at a time, from its seed corpus (with an
# odd number of targets the last runs as two processes of SECONDS/2), and prints the seconds and
# executions of each. Fails if a regression input or the fuzzing finds a crash, a
# sanitizer report, a leak or an exception other than gnp::input_error; the input that did it is
# left in build/fuzz/artifacts/TARGET/.
# Usage: [GNP_FUZZ_FLAGS="-O1 -g1"] [GNP_FUZZ_BUILD=DIR] [GNP_FUZZ_SEED=N] scripts/fuzz.sh [SECONDS]
# GNP_FUZZ_BUILD names a build tree already configured with -DGNP_BUILD_FUZZ=ON (scripts/test.sh
# passes its address,undefined build); without it the script configures build/fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build=${GNP_FUZZ_BUILD:-build/fuzz}
targets=(checkpoint config model fll_reader start_file)

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
build_start=$SECONDS
if [[ -z ${GNP_FUZZ_BUILD:-} ]]; then
  # Line tables for exact traces. Alone, the stage's time is mostly the build, and -O0 compiles
  # in about two thirds of the time of -O1, for a quarter to a half of the executions;
  # GNP_FUZZ_FLAGS="-O1 -g1" for long sessions.
  flags=${GNP_FUZZ_FLAGS:--O0 -g1}
  cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DGNP_BUILD_FUZZ=ON \
    -DGNP_WERROR=ON -DGNP_BUILD_TESTS=OFF -DGNP_BUILD_BENCH=OFF -DGNP_UNITY_BUILD=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$flags" "${launcher[@]}" \
    >/dev/null
elif ! grep -q '^GNP_BUILD_FUZZ:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; then
  echo "fuzz: $build is not a build configured with -DGNP_BUILD_FUZZ=ON" >&2
  exit 2
fi
# Only the fuzz targets and the framework folders they link (not the command or the tests).
cmake --build "$build" -j "$(nproc)" --target gnp_fuzz
echo "fuzz targets built in $((SECONDS - build_start)) s"

export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
status=0

for t in "${targets[@]}"; do
  shopt -s nullglob
  kept=(fuzz/regressions/"$t"/*)
  shopt -u nullglob
  ((${#kept[@]})) || continue
  echo "replaying ${#kept[@]} regression inputs of $t"
  if ! "$build/fuzz/${t}_fuzz" "${kept[@]}" >"$build/fuzz/$t.replay.log" 2>&1; then
    tail -n 40 "$build/fuzz/$t.replay.log"
    echo "fuzz: a regression input of $t fails (log: $build/fuzz/$t.replay.log)"
    status=1
  fi
done
((status == 0)) || exit 1

# The seeds: the shipped files of each kind, and small generated ones where none are shipped.
seeds() {  # target
  case $1 in
    fll_reader) echo configs/fuzzy/*.fll tests/data/fuzzy/*.fll ;;
    config) echo configs/*.json fuzz/corpus/config/* ;;
    *) echo fuzz/corpus/"$1"/* ;;
  esac
}

# Jobs of "target part seconds", run two at a time. With an odd number of targets the last one
# runs as two processes of half the time each, side by side on one corpus, so that no core idles
# through a round of its own.
jobs_list=()
for ((i = 0; i < ${#targets[@]}; ++i)); do
  if ((i == ${#targets[@]} - 1 && ${#targets[@]} % 2 == 1)); then
    half=$(((seconds + 1) / 2))
    jobs_list+=("${targets[i]} 1 $half" "${targets[i]} 2 $half")
  else
    jobs_list+=("${targets[i]} 0 $seconds")
  fi
done

declare -A started pid_of
run() {  # target, part (0: whole; 1, 2: halves), seconds
  local t=$1 part=$2 secs=$3 seed_dir=$build/fuzz/seeds/$1 corpus=$build/fuzz/corpus/$1
  local log=$build/fuzz/$t.log
  ((part == 2)) && log=$build/fuzz/$t.2.log
  if ((part < 2)); then
    rm -rf "$seed_dir" "$corpus"
    mkdir -p "$seed_dir" "$corpus" "$build/fuzz/artifacts/$t"
    # shellcheck disable=SC2046
    cp $(seeds "$t") "$seed_dir"/
  fi
  # GNP_FUZZ_SEED fixes libFuzzer's random seed (the second half of a split target takes the
  # next one); unset, every process draws its own.
  local seed_flag=()
  [[ -n ${GNP_FUZZ_SEED:-} ]] && seed_flag=(-seed=$((GNP_FUZZ_SEED + (part == 2 ? 1 : 0))))
  "$build/fuzz/${t}_fuzz" "$corpus" "$seed_dir" "${seed_flag[@]}" -max_total_time="$secs" \
    -timeout=60 -print_final_stats=1 -artifact_prefix="$build/fuzz/artifacts/$t/" >"$log" 2>&1 &
  pid_of[$!]="$t $part $log"
  started[$!]=$SECONDS
}
finished() {  # pid status
  local t part log runs name
  read -r t part log <<<"${pid_of[$1]}"
  name=$t
  ((part > 0)) && name="$t ($part/2)"
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  printf '  %-16s %4d s %10s executions\n' "$name" $((SECONDS - started[$1])) "${runs:-?}"
  if (($2 != 0)); then
    tail -n 40 "$log"
    echo "fuzz: $t found a problem (log: $log, input in $build/fuzz/artifacts/$t/)"
    status=1
  fi
}

fuzz_start=$SECONDS
echo "fuzzing each target for $seconds s, two processes at a time:"
pending=("${jobs_list[@]}")
running=0
while ((${#pending[@]} || running)); do
  if ((${#pending[@]})) && ((running < 2)); then
    # shellcheck disable=SC2086
    run ${pending[0]}
    pending=("${pending[@]:1}")
    running=$((running + 1))
    continue
  fi
  done_status=0
  wait -n -p done_pid || done_status=$?
  running=$((running - 1))
  finished "$done_pid" "$done_status"
done
echo "fuzzed in $((SECONDS - fuzz_start)) s"
exit "$status"

#!/usr/bin/env bash
# Builds gnp three times and runs the test suite in each build:
#   release  - the whole suite, warnings as errors, plus the clang-format check; built with the
#              MPI island transport, whose tests (tests/islands/mpi.sh) run mpirun -np 2;
#   asan     - the whole suite under AddressSanitizer and UndefinedBehaviorSanitizer (clang), and
#              the libFuzzer targets, fuzzed in the last stage;
#   tsan     - the tests that touch threads (their names contain Parallel, Threads or Cli)
#              under ThreadSanitizer.
# Fails if any build or any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh test

jobs=$(nproc)
# Open MPI refuses to run as root unless told that it is meant (CI containers run as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Unity batches halve a clean build (CMakeLists.txt); a compiler cache is used when the machine
# has one and is never needed.
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
configure() {  # dir, extra cmake args...
  local dir=$1
  shift
  cmake -S . -B "$dir" -G Ninja -DGNP_WERROR=ON -DGNP_BUILD_TESTS=ON -DGNP_UNITY_BUILD=ON \
    "${launcher[@]}" "$@" >/dev/null
}
# Wall time per stage, printed at the end: what a change costs to check.
stage_times=()
stage_start=$SECONDS
stage_name=""
stage() {  # name
  if [[ -n $stage_name ]]; then stage_times+=("$stage_name $((SECONDS - stage_start)) s"); fi
  stage_name=$1
  stage_start=$SECONDS
  echo "== $1 ($(date +%T))"
}

stage "format check"
mapfile -t sources < <(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find . -name '*.[ch]pp' -not -path './build*')
if ((${#sources[@]})); then clang-format --dry-run --Werror "${sources[@]}"; fi

stage "release build"
configure build/release -DCMAKE_BUILD_TYPE=Release -DGNP_BUILD_BENCH=ON -DGNP_WITH_MPI=ON
cmake --build build/release -j "$jobs"
stage "release tests"
ctest --test-dir build/release --output-on-failure -j "$jobs"

stage "address,undefined build"
# Sanitizer builds: -O1 with line tables only compiles fast and still gives exact stack traces;
# assertions stay on. This one is clang's: it compiles the sanitized framework in three quarters
# of gcc's time, and the libFuzzer targets of the fuzz stage are built in the same tree (the
# framework carries the coverage instrumentation they need), so nothing is compiled twice.
sanitizer_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
  -DGNP_BUILD_BENCH=OFF)
configure build/asan "${sanitizer_flags[@]}" -DCMAKE_CXX_COMPILER=clang++ \
  -DGNP_SANITIZE=address,undefined -DGNP_BUILD_FUZZ=ON
cmake --build build/asan -j "$jobs"
stage "address,undefined tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
  GNP_TEST_PROFILE=sanitize ctest --test-dir build/asan --output-on-failure -j "$jobs"

stage "thread build"
configure build/tsan "${sanitizer_flags[@]}" -DGNP_SANITIZE=thread
# Only what the thread tests run: the command and the test binaries with Parallel or Threads
# suites (tests/{core,control,fitness,fuzzy,sim,soccer}); the rest is covered by the two builds
# above.
cmake --build build/tsan -j "$jobs" --target gnp gnp_core_tests gnp_control_tests \
  gnp_fitness_tests gnp_fuzzy_tests gnp_sim_tests gnp_soccer_tests
stage "thread tests"
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 GNP_TEST_PROFILE=sanitize \
  ctest --test-dir build/tsan --output-on-failure -j "$jobs" -R 'Parallel|Threads|Cli'

stage "fuzz"
# The libFuzzer targets of the address,undefined build: their kept regression inputs, then 20 s
# of fuzzing each (docs/fuzzing.md). At -O1 that is 3 to 8 times the executions the 30 s of the
# -O0 build of scripts/fuzz.sh used to run, and keeps the command under 15 minutes. The seed is
# fixed, so that this stage explores the same inputs on every run of the same code and a red run
# can be repeated; fuzzing by hand (docs/fuzzing.md) draws new seeds.
GNP_FUZZ_BUILD=build/asan GNP_FUZZ_SEED=1 scripts/fuzz.sh 20

stage "done"
echo "== all test builds passed ($(date +%T)); wall time per stage:"
printf '   %s\n' "${stage_times[@]}"

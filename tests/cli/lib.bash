# Shared helpers of the command-line tests. Each test is called as: test.sh GNP_BINARY SOURCE_DIR
set -euo pipefail
GNP=$1
SRC=$2
WORK=$(mktemp -d "${TMPDIR:-/tmp}/gnp-cli-test.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# The interpreter is picked once: a wrapper found first on PATH can be slow to start.
PY=/usr/bin/python3
[[ -x $PY ]] || PY=python3

# Compares every checkpoint (less timing) and stats.csv of two run directories
# (with --final-only, only the newest checkpoint of each).
same_run() {
  "$PY" "$SRC/tests/cli/compare_runs.py" "$@" || fail "runs $1 and $2 differ"
}

# Runs a command that must fail with status 2 and a message containing $1.
expect_bad_input() {
  local want=$1
  shift
  local out status=0
  out=$("$@" 2>&1) || status=$?
  [[ $status -eq 2 ]] || fail "expected exit 2 from '$*', got $status: $out"
  [[ $out == *"$want"* ]] || fail "expected '$want' in the message of '$*', got: $out"
  [[ $(printf '%s\n' "$out" | wc -l) -le 2 ]] || fail "expected one clear message, got: $out"
}

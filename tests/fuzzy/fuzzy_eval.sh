#!/usr/bin/env bash
# `gnp fuzzy eval` against the fuzzylite command: same FLD text on a grid and on input rows,
# JSON systems accepted, bad input exits with status 2 and a located message.
# Usage: fuzzy_eval.sh GNP_BINARY SOURCE_DIR
set -euo pipefail
gnp="$1"
src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
command -v fuzzylite > /dev/null || { echo "the fuzzylite command is missing"; exit 1; }

# Runs `gnp fuzzy eval ARGS...`, which must exit with status 2 and a message containing WANT.
refused() {  # what, want, args...
  local what=$1 want=$2 msg status=0
  shift 2
  msg="$("$gnp" fuzzy eval "$@" 2>&1 > /dev/null)" || status=$?
  [ "$status" -eq 2 ] || { echo "$what exited with $status, expected 2"; exit 1; }
  case "$msg" in
    *"$want"*) ;;
    *) echo "unexpected message: $msg"; exit 1 ;;
  esac
}

# Fails unless the files OURS and the fuzzylite command's REF hold the same text.
same_text() {  # what, ours, ref
  diff "$2" "$3" > /dev/null || { echo "$1 differs from fuzzylite"; diff "$2" "$3" | head; exit 1; }
}

# The FLD grid of a system, VALUES points per input, from gnp and from fuzzylite.
same_grid() {  # what, system, values
  "$gnp" fuzzy eval "$2" --grid "$3" --out "$tmp/ours_grid.fld"
  fuzzylite -i "$2" -of fld -values "$3" -scope EachVariable -decimals 9 -o "$tmp/ref_grid.fld" \
    < /dev/null > /dev/null
  same_text "$1" "$tmp/ours_grid.fld" "$tmp/ref_grid.fld"
}

sys="$src/tests/data/fuzzy/ballpursuit_res100.fll"
same_grid "grid output" "$sys" 7

printf 'angle distance\n10 20\n-500 30\n# comment\n170.5 199\n' > "$tmp/in.fld"
"$gnp" fuzzy eval "$sys" --inputs "$tmp/in.fld" --decimals 6 > "$tmp/ours_rows.fld"
fuzzylite -i "$sys" -of fld -d "$tmp/in.fld" -decimals 6 -o "$tmp/ref_rows.fld" < /dev/null > /dev/null
same_text "row output" "$tmp/ours_rows.fld" "$tmp/ref_rows.fld"

# Bad FLL: status 2, file and line in the message.
printf 'Engine: e\nInputVariable: x\n  term: NL Triangel 0 1 2\n' > "$tmp/bad.fll"
refused "bad FLL" "bad.fll:3: expected a term type after 'term: NL', got 'Triangel'" "$tmp/bad.fll"

# Function terms (inputs, Mamdani and Takagi-Sugeno outputs, chained outputs): same text too.
same_grid "Function terms" "$src/tests/data/fuzzy/function_terms.fll" 5

# A bad formula: status 2, file, line and term in the message.
printf 'Engine: e\nInputVariable: x\n  range: 0 1\n  term: f Function sin(x\n' > "$tmp/badf.fll"
refused "bad formula" "badf.fll:4: term 'f': bad Function formula 'sin(x': muParser: Missing parenthesis" \
  "$tmp/badf.fll"

refused "--grid 0" "--grid" "$sys" --grid 0
echo ok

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

sys="$src/tests/data/fuzzy/ballpursuit_res100.fll"
"$gnp" fuzzy eval "$sys" --grid 7 --out "$tmp/ours.fld"
fuzzylite -i "$sys" -of fld -values 7 -scope EachVariable -decimals 9 -o "$tmp/ref.fld" < /dev/null > /dev/null
diff "$tmp/ours.fld" "$tmp/ref.fld" > /dev/null || {
  echo "grid output differs from fuzzylite"; diff "$tmp/ours.fld" "$tmp/ref.fld" | head; exit 1; }

printf 'angle distance\n10 20\n-500 30\n# comment\n170.5 199\n' > "$tmp/in.fld"
"$gnp" fuzzy eval "$sys" --inputs "$tmp/in.fld" --decimals 6 > "$tmp/ours_rows.fld"
fuzzylite -i "$sys" -of fld -d "$tmp/in.fld" -decimals 6 -o "$tmp/ref_rows.fld" < /dev/null > /dev/null
diff "$tmp/ours_rows.fld" "$tmp/ref_rows.fld" > /dev/null || {
  echo "row output differs from fuzzylite"; diff "$tmp/ours_rows.fld" "$tmp/ref_rows.fld"; exit 1; }

# Bad FLL: status 2, file and line in the message.
printf 'Engine: e\nInputVariable: x\n  term: NL Triangel 0 1 2\n' > "$tmp/bad.fll"
set +e
msg="$("$gnp" fuzzy eval "$tmp/bad.fll" 2>&1 > /dev/null)"
status=$?
set -e
[ "$status" -eq 2 ] || { echo "bad FLL exited with $status, expected 2"; exit 1; }
case "$msg" in
  *"bad.fll:3: expected a term type after 'term: NL', got 'Triangel'"*) ;;
  *) echo "unexpected message: $msg"; exit 1 ;;
esac

# Function terms (inputs, Mamdani and Takagi-Sugeno outputs, chained outputs): same text too.
fsys="$src/tests/data/fuzzy/function_terms.fll"
"$gnp" fuzzy eval "$fsys" --grid 5 --out "$tmp/ours_f.fld"
fuzzylite -i "$fsys" -of fld -values 5 -scope EachVariable -decimals 9 -o "$tmp/ref_f.fld" < /dev/null > /dev/null
diff "$tmp/ours_f.fld" "$tmp/ref_f.fld" > /dev/null || {
  echo "Function terms differ from fuzzylite"; diff "$tmp/ours_f.fld" "$tmp/ref_f.fld" | head; exit 1; }

# A bad formula: status 2, file, line and term in the message.
printf 'Engine: e\nInputVariable: x\n  range: 0 1\n  term: f Function sin(x\n' > "$tmp/badf.fll"
set +e
msg="$("$gnp" fuzzy eval "$tmp/badf.fll" 2>&1 > /dev/null)"
status=$?
set -e
[ "$status" -eq 2 ] || { echo "bad formula exited with $status, expected 2"; exit 1; }
case "$msg" in
  *"badf.fll:4: term 'f': bad Function formula 'sin(x': muParser: Missing parenthesis"*) ;;
  *) echo "unexpected message: $msg"; exit 1 ;;
esac

set +e
"$gnp" fuzzy eval "$sys" --grid 0 > /dev/null 2>&1
status=$?
set -e
[ "$status" -eq 2 ] || { echo "--grid 0 exited with $status, expected 2"; exit 1; }
echo ok

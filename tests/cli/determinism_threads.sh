#!/usr/bin/env bash
# Threads 1 and 2 give byte-identical checkpoints (less timing) and stats.csv.
source "$(dirname "$0")/lib.bash"
"$GNP" run --config "$SRC/configs/rastrigin.json" --threads 1 --out A --quiet --generations 30
"$GNP" run --config "$SRC/configs/rastrigin.json" --threads 2 --out B --quiet --generations 30
same_run A B
[[ $(wc -l <A/stats.csv) -eq 31 ]] || fail "expected 30 rows in stats.csv"
echo "threads 1 and 2: identical"

#!/usr/bin/env bash
# 20 generations in one go equal 10 generations then `gnp resume --generations 20`.
source "$(dirname "$0")/lib.bash"
"$GNP" run --config "$SRC/configs/rastrigin.json" --threads 2 --out full --quiet --generations 20
"$GNP" run --config "$SRC/configs/rastrigin.json" --threads 2 --out part --quiet --generations 10
"$GNP" resume part --generations 20 --threads 1 --quiet
cmp full/stats.csv part/stats.csv || fail "stats.csv differs after resume"
same_run full part --final-only
cmp full/config.json part/config.json || fail "config.json differs after resume"
# Resuming a finished run does nothing and succeeds.
"$GNP" resume part --quiet
cmp full/stats.csv part/stats.csv || fail "resuming a finished run changed stats.csv"
echo "resume: identical"

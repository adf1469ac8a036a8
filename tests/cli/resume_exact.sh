#!/usr/bin/env bash
# 20 generations in one go equal 10 generations then `gnp resume --generations 20`.
source "$(dirname "$0")/lib.bash"
"$GNP" run --config "$SRC/configs/rastrigin.json" --threads 2 --out full --quiet --generations 20
"$GNP" run --config "$SRC/configs/rastrigin.json" --threads 2 --out part --quiet --generations 10
"$GNP" resume part --generations 20 --threads 1 --quiet
cmp full/stats.csv part/stats.csv || fail "stats.csv differs after resume"
same_run full part --final-only
cmp full/config.json part/config.json || fail "config.json differs after resume"
# --checkpoint-wait writes every generation (the loop waits for each write): the kept set is
# then the config's alone (keep_last 3, keep_every 10), and the run computes the same (its
# checkpoints hold the config that says so).
"$GNP" run --config "$SRC/configs/rastrigin.json" --threads 2 --out waited --quiet --generations 20 \
  --checkpoint-wait
[[ $(ls waited/checkpoints | tr '\n' ' ') == "gen-000000.json gen-000010.json gen-000017.json gen-000018.json gen-000019.json " ]] ||
  fail "--checkpoint-wait kept $(ls waited/checkpoints | tr '\n' ' ')"
cmp full/stats.csv waited/stats.csv || fail "stats.csv differs with --checkpoint-wait"
# Resuming a finished run does nothing and succeeds.
"$GNP" resume part --quiet
cmp full/stats.csv part/stats.csv || fail "resuming a finished run changed stats.csv"
echo "resume: identical"

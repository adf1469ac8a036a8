#!/usr/bin/env bash
# A corrupt newest checkpoint is skipped with a message; a wrong format version or a changed
# config is refused with exit 2 naming the file and the field.
source "$(dirname "$0")/lib.bash"
"$GNP" run --config "$SRC/configs/rastrigin.json" --out ref --quiet --generations 12
"$GNP" run --config "$SRC/configs/rastrigin.json" --out run --quiet --generations 8

# Truncated newest checkpoint: resume falls back to gen 6 and still ends identical.
f=run/checkpoints/gen-000007.json
head -c 200 "$f" >"$f.cut" && mv "$f.cut" "$f"
"$GNP" resume run --generations 12 --quiet 2>err.txt
grep -q "skipping run/checkpoints/gen-000007.json" err.txt || fail "no skip message: $(cat err.txt)"
[[ -f run/checkpoints/gen-000007.json.corrupt ]] || fail "corrupt file was not kept aside"
cmp ref/stats.csv run/stats.csv || fail "stats differ after fallback resume"
same_run ref run --final-only

# Wrong format version.
"$GNP" run --config "$SRC/configs/rastrigin.json" --out ver --quiet --generations 3
"$PY" - ver/checkpoints/gen-000002.json <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["version"] = 99
json.dump(d, open(sys.argv[1], "w"))
PY
expect_bad_input "ver/checkpoints/gen-000002.json: version" "$GNP" resume ver --quiet

# A config edited after the run started.
"$GNP" run --config "$SRC/configs/rastrigin.json" --out cfg --quiet --generations 3
"$PY" - cfg/config.json <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["seed"] = 999
json.dump(d, open(sys.argv[1], "w"))
PY
expect_bad_input "config_sha256" "$GNP" resume cfg --quiet

# Not a run directory; an existing run as --out.
expect_bad_input "not a run directory" "$GNP" resume nowhere
expect_bad_input "already holds a run" "$GNP" run --config "$SRC/configs/rastrigin.json" --out cfg
echo "checkpoint refusals: ok"

#!/usr/bin/env bash
# A corrupt or changed newest checkpoint is skipped with a message; a wrong format version or a
# changed config is refused with exit 2 naming the file and the field.
source "$(dirname "$0")/lib.bash"
# Every generation written (no coalescing): the cases below change given generations.
"$PY" - "$SRC/configs/rastrigin.json" >every.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["checkpoint"]["coalesce"] = False
print(json.dumps(c))
PY
"$GNP" run --config every.json --out ref --quiet --generations 12
"$GNP" run --config every.json --out run --quiet --generations 8

# Truncated newest checkpoint: resume falls back to gen 6 and still ends identical.
f=run/checkpoints/gen-000007.json
head -c 200 "$f" >"$f.cut" && mv "$f.cut" "$f"
"$GNP" resume run --generations 12 --quiet 2>err.txt
grep -q "skipping run/checkpoints/gen-000007.json" err.txt || fail "no skip message: $(cat err.txt)"
[[ -f run/checkpoints/gen-000007.json.corrupt ]] || fail "corrupt file was not kept aside"
cmp ref/stats.csv run/stats.csv || fail "stats differ after fallback resume"
same_run ref run --final-only

# Checkpoints changed after they were written (format version 3 carries a checksum of its
# content), and checks every version gets: each is set aside and an older one used, and the
# resumed run ends identical to the uninterrupted one.
tamper() {  # name, python statement editing the newest checkpoint's document d
  rm -rf "$1"
  "$GNP" run --config every.json --out "$1" --quiet --generations 8
  "$PY" - "$1/checkpoints/gen-000007.json" "$2" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
exec(sys.argv[2])
json.dump(d, open(sys.argv[1], "w"), separators=(",", ":"))
PY
}
expect_set_aside() {  # run, message
  "$GNP" resume "$1" --generations 12 --quiet 2>err.txt || fail "resume of $1 failed: $(cat err.txt)"
  grep -q "skipping $1/checkpoints/gen-000007.json: $2" err.txt ||
    fail "$1: expected '$2' in: $(cat err.txt)"
  [[ -f $1/checkpoints/gen-000007.json.corrupt ]] || fail "$1: the changed file was not kept aside"
  same_run ref "$1" --final-only
}
tamper gene 'g = d["population"][3]["genome"]["values"]; g[0] = g[0] + 1e-9'
expect_set_aside gene "content_sha256: the content does not match its checksum"
tamper fitness 'd["population"][0]["fitness"] = 0.0'
expect_set_aside fitness "content_sha256: the content does not match its checksum"
tamper nochecksum 'd.pop("content_sha256")'
expect_set_aside nochecksum "content_sha256: missing"
# Without a checksum (a version 2 file), the semantic checks still hold.
tamper stage 'd["version"] = 2; d.pop("content_sha256"); d["resume_stage"] = 99'
expect_set_aside stage "resume_stage: 99 is past the pipeline's 5 stages"
tamper generation 'd["version"] = 2; d.pop("content_sha256"); d["generation"] = 99'
expect_set_aside generation "generation: 99 does not match the file name"
# A checkpoint copied under another generation's name.
rm -rf renamed
"$GNP" run --config every.json --out renamed --quiet --generations 8
cp renamed/checkpoints/gen-000005.json renamed/checkpoints/gen-000007.json
expect_set_aside renamed "generation: 5 does not match the file name"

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

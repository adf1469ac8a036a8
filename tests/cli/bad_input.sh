#!/usr/bin/env bash
# Bad configs and flags exit 2 with one message naming the field; none is ignored.
source "$(dirname "$0")/lib.bash"
mk() {  # name, python expression editing config c
  "$PY" - "$SRC/configs/rastrigin.json" "$2" >"$1.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
exec(sys.argv[2])
print(json.dumps(c))
PY
}
mk pop0 'c["population_size"] = 0'
expect_bad_input "pop0.json: population_size: must be >= 2, got 0" "$GNP" run --config pop0.json --out x
mk negrate 'c["pipeline"][4]["params"]["crossover"]["params"]["probability"] = -0.1'
expect_bad_input "pipeline[4].params.crossover.params.probability: must be >= 0, got -0.1" \
  "$GNP" run --config negrate.json --out x
mk unknownfit 'c["problem"] = {"id": "rastrign"}'
expect_bad_input "problem.id: unknown problem (real-vector) 'rastrign'" "$GNP" run --config unknownfit.json --out x
# Ids of earlier versions written in snake case are refused, naming the kebab-case id.
mk snakegenome 'c["genome"]["id"] = "real_vector"'
expect_bad_input "snakegenome.json: genome.id: unknown genome kind 'real_vector'; did you mean 'real-vector'?" \
  "$GNP" run --config snakegenome.json --out x
mk wrongtype 'c["seed"] = "one"'
expect_bad_input "seed: must be an integer, got string" "$GNP" run --config wrongtype.json --out x
mk typo 'c["stop"]["generatons"] = 5'
expect_bad_input "stop.generatons: unknown key" "$GNP" run --config typo.json --out x
printf '{"seed": 1,' >broken.json
expect_bad_input "broken.json: not valid JSON" "$GNP" run --config broken.json --out x
expect_bad_input "missing.json: cannot open file" "$GNP" run --config missing.json --out x
expect_bad_input "--threads" "$GNP" run --config "$SRC/configs/rastrigin.json" --threads -1 --out x
expect_bad_input "generations" "$GNP" run --config "$SRC/configs/rastrigin.json" --generations abc
expect_bad_input "stop.generations: must be >= 1, got 0" "$GNP" run --config "$SRC/configs/rastrigin.json" --generations 0 --out x
expect_bad_input "checkpoint.format: must be one of json, cbor" "$GNP" run --config "$SRC/configs/rastrigin.json" --checkpoint-format xml --out x
expect_bad_input "checkpoint.every: must be >= 1, got 0" "$GNP" run --config "$SRC/configs/rastrigin.json" --checkpoint-every 0 --out x
expect_bad_input "checkpoint.every: an island run writes a checkpoint every generation, got 5" \
  "$GNP" run --config "$SRC/configs/rastrigin.json" --checkpoint-every 5 --islands 2 --out x
expect_bad_input "unknownfit.json: problem.id" "$GNP" config validate unknownfit.json
# Numbers that do not fit their field are refused, never wrapped or rounded; no library text.
mk bigseed 'c["seed"] = 2**63'
expect_bad_input "bigseed.json: seed: must be at most 9223372036854775807" \
  "$GNP" run --config bigseed.json --out x
mk hugeseed 'c["seed"] = 10**30'
expect_bad_input "hugeseed.json: seed: must be an integer of at most 9223372036854775807" \
  "$GNP" run --config hugeseed.json --out x
"$PY" -c 'print(open("bigseed.json").read().replace("9223372036854775808", "1e400"))' >overflow.json
expect_bad_input "overflow.json: not valid JSON: number overflow parsing '1e400'" \
  "$GNP" run --config overflow.json --out x
out=$("$GNP" run --config overflow.json --out x 2>&1 || true)
[[ $out != *"json.exception"* ]] || fail "library text in a message: $out"
mk stoparray 'c["stop"] = [1, 2]'
expect_bad_input "stoparray.json: stop: must be an object, got array" \
  "$GNP" run --config stoparray.json --generations 3 --out x
mkdir -p adir
expect_bad_input "adir: is a directory, not a file" "$GNP" run --config adir --out x
mk longkey 'c["k" * 3000000] = 1'
out=$("$GNP" config validate longkey.json 2>&1 || true)
[[ ${#out} -lt 600 && $out == *"bytes in all): unknown key"* ]] ||
  fail "a 3 MB unknown key was not cut: ${out:0:200}..."
# A number no double holds is bad input wherever JSON enters, not a library exception.
expect_bad_input "--controller: not a plug-in id or valid JSON" \
  "$GNP" eval --controller '{"id": "pursue", "params": {"speed": 1e400}}'
printf '{"name": "x", "inputs": [{"name": "a", "range": [0, 1e400]}]}' >overflow_system.json
expect_bad_input "overflow_system.json: invalid JSON" "$GNP" fuzzy eval overflow_system.json
# A flag's value of any size is cut too (the command-line parser quotes it).
out=$("$GNP" run --config "$SRC/configs/rastrigin.json" --threads "$(printf 'x%.0s' {1..100000})" \
  --out x 2>&1 || true)
[[ ${#out} -lt 800 && $out == *"--threads"* ]] || fail "a 100 kB flag value was not cut: ${out:0:200}..."
# Sizes that could not be met are refused where they enter.
mk longepisode 'c.update({"genome": {"id": "gnp"}, "problem": {"id": "soccer", "params": {"episode": {"steps": 10**12}}}}); c.pop("pipeline")'
expect_bad_input "longepisode.json: problem.params.episode.steps: must be <= 1e+07" \
  "$GNP" run --config longepisode.json --out x
expect_bad_input "--episodes: must be <= 1000000, got 2000000000" \
  "$GNP" sim --controller pursue --steps 10 --episodes 2000000000
expect_bad_input "--steps: must be <= 10000000" "$GNP" eval --controller pursue --steps 1000000000000
[[ ! -e x ]] || fail "a refused run left a directory behind"
mk maxseed 'c["seed"] = 2**63 - 1; c["stop"] = {"generations": 2}'
"$GNP" run --config maxseed.json --out maxseed --quiet
"$GNP" resume maxseed --generations 3 --quiet || fail "a run with seed 2^63 - 1 does not resume"
grep -q '"seed": 9223372036854775807' maxseed/config.json || fail "seed 2^63 - 1 was not kept exact"
[[ ! -e x ]] || fail "a refused run left a directory behind"
# The shipped experiment configs and the documented default validate (compare.json and
# compare-flagship.json are suites of them, checked by gnp compare's own tests).
for c in "$SRC"/configs/*.json; do
  [[ $(basename "$c") == compare*.json ]] && continue
  "$GNP" config validate "$c" >/dev/null || fail "$c does not validate"
done
"$GNP" config default >default.json
"$GNP" config validate default.json >/dev/null || fail "gnp config default does not validate"
[[ $("$GNP" list) == *rastrigin* ]] || fail "gnp list does not show rastrigin"
echo "bad input: ok"

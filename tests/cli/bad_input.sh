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
expect_bad_input "problem.id: unknown problem (real_vector) 'rastrign'" "$GNP" run --config unknownfit.json --out x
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

#pragma once
// The JSON form of a system, equivalent to FLL:
//
//   {"format": "gnp-fuzzy", "version": 1, "name": "BallPursuit", "description": "",
//    "inputs": [{"name": "angle", "description": "", "enabled": true, "range": [-180, 180],
//                "lock_range": false,
//                "terms": [{"name": "NL", "type": "Triangle", "parameters": [-240, -180, -120]}]}],
//    "outputs": [{"name": "steering", ..., "aggregation": "Maximum",
//                 "defuzzifier": {"type": "Centroid", "resolution": 100},
//                 "default": null, "lock_previous": false, "terms": [...]}],
//    "rule_blocks": [{"name": "rules", "description": "", "enabled": true,
//                     "conjunction": "Minimum", "disjunction": "Maximum",
//                     "implication": "Minimum", "activation": "General",
//                     "rules": ["if angle is NL then steering is NL", ...]}]}
//
// Missing norms and defuzzifiers are null; NaN and infinite numbers are the strings "nan",
// "inf", "-inf" (a null default also means NaN). Term parameters include the height last when it
// is not 1, as in FLL. Weighted defuzzifiers: {"type": "WeightedAverage", "weighted": "Automatic"}.

#include <string>

#include <nlohmann/json.hpp>

#include "fuzzy/system.hpp"

namespace gnp::fuzzy {

nlohmann::json to_json(const fuzzy::system& s);

/// Builds and validates a system from its JSON form. `where` prefixes messages (a file name);
/// errors name the field, e.g. `sys.json: outputs[0].defuzzifier.type: unknown defuzzifier 'X'`.
fuzzy::system system_from_json(const nlohmann::json& j, const std::string& where = {});

/// Reads a system from a file: FLL for `.fll`, JSON for `.json` (by extension). Throws
/// `input_error` for an unreadable file, an unknown extension or a bad system.
fuzzy::system load_system(const std::string& path);

}  // namespace gnp::fuzzy

#pragma once
// Reading and writing the fuzzylite language (FLL), version 6:
//
//   Engine: BallPursuit
//   InputVariable: angle
//     enabled: true
//     range: -180.000 180.000
//     lock-range: false
//     term: NL Triangle -240.000 -180.000 -120.000
//   OutputVariable: steering
//     enabled: true
//     range: -30.000 30.000
//     lock-range: false
//     aggregation: Maximum
//     defuzzifier: Centroid 100
//     default: nan
//     lock-previous: false
//     term: NL Triangle -40.000 -30.000 -20.000
//   RuleBlock: rules
//     enabled: true
//     conjunction: Minimum
//     disjunction: Maximum
//     implication: Minimum
//     activation: General
//     rule: if angle is NL then steering is NL
//
// `#` starts a comment; blank lines are ignored; `none` names a missing norm or defuzzifier.
// Obsolete fuzzylite 5 keys are accepted as fuzzylite 6 does (`accumulation:` for
// `aggregation:`, `activation: <TNorm>` for `implication:`, `lock-valid:` for `lock-previous:`).

#include <string>
#include <string_view>

#include "fuzzy/system.hpp"

namespace gnp::fuzzy {

/// Parses FLL text. `file` names the source in messages (may be empty). Throws `input_error`
/// located at `file:line` saying what was expected, e.g.
/// `bad.fll:12: expected a term type after 'term: NL', got 'Triangel'`. The result is validated.
fuzzy::system parse_fll(std::string_view text, std::string_view file = {});

/// Reads and parses an FLL file; an unreadable file is an `input_error` too.
fuzzy::system read_fll_file(const std::string& path);

/// FLL text of a system, in fuzzylite's layout, with numbers written so that they read back to
/// the same doubles: parse_fll(write_fll(s)) == s.
std::string write_fll(const fuzzy::system& s);

}  // namespace gnp::fuzzy

#pragma once
// Rules and rule blocks in fuzzylite's language:
//
//   if angle is not very NL and (distance is N or distance is M) then steering is NL with 0.5
//
// The condition is a tree of propositions `variable is [hedge ...] term` (or `variable is any`)
// joined by `and` (binding tighter) and `or`, with parentheses; a variable may be an input or an
// output (then its activation degree for that term, from the rules evaluated before it in the
// same call). The conclusion is one or more `output is [hedge ...] term` joined by `and`; hedges
// there modify the rule's activation degree in place, as fuzzylite 6 does, so that a conclusion
// starts from the degree the one before it left. `with w` multiplies the activation degree by w.
// A rule fires when weight x degree > 1e-6.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/hedge.hpp"
#include "fuzzy/norm.hpp"
#include "fuzzy/variable.hpp"

namespace gnp::fuzzy {

/// `variable is hedges... term`. With a trailing `any` hedge the term is unused.
struct proposition {
  bool output = false;        ///< the variable is an output variable
  std::size_t variable = 0;   ///< index among the inputs or the outputs
  std::size_t term = 0;       ///< index among the variable's terms
  std::vector<hedge> hedges;  ///< in reading order; applied last to first
  friend bool operator==(const proposition&, const proposition&) = default;
};

/// One element of a condition in postfix order: a proposition, or an operator combining the two
/// values below it on the stack.
struct condition_token {
  enum class type { proposition, and_op, or_op };
  type kind = type::proposition;
  proposition prop;  ///< for type::proposition
  friend bool operator==(const condition_token&, const condition_token&) = default;
};

struct rule {
  std::string text;  ///< as written (without the `rule:` key)
  double weight = 1.0;
  std::vector<condition_token> condition;  ///< postfix
  std::vector<proposition> conclusions;    ///< always output propositions
  friend bool operator==(const rule&, const rule&) = default;
};

/// Parses a rule's text against the variables it names. Throws `std::invalid_argument` whose
/// message says what was expected and what was found, e.g. "expected a term of 'angle' after
/// 'angle is', got 'NX'"; the FLL and JSON readers add the location.
rule parse_rule(std::string_view text, const std::vector<input_variable>& inputs,
                const std::vector<output_variable>& outputs);

struct rule_block {
  std::string name;
  std::string description;
  bool enabled = true;
  std::optional<t_norm> conjunction = t_norm::minimum;  ///< needed by rules with `and`
  std::optional<s_norm> disjunction = s_norm::maximum;  ///< needed by rules with `or`
  std::optional<t_norm> implication = t_norm::minimum;  ///< needed by integral defuzzifiers
  std::string activation = "General";                   ///< only General is supported
  std::vector<rule> rules;
  friend bool operator==(const rule_block&, const rule_block&) = default;
};

}  // namespace gnp::fuzzy

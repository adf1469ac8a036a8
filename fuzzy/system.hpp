#pragma once
// A fuzzy inference system: input and output variables and rule blocks, as read from an FLL or
// JSON file. It is plain data; `engine` and `compiled_engine` evaluate it.
//
// Mamdani and Takagi-Sugeno systems are the same structure: an output with an integral
// defuzzifier (Centroid, ...) is Mamdani, one with a weighted defuzzifier (WeightedAverage,
// WeightedSum) over Constant/Linear terms is Takagi-Sugeno. Both may mix in one system.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/rule.hpp"
#include "fuzzy/variable.hpp"

namespace gnp::fuzzy {

struct system {
  std::string name;
  std::string description;
  std::vector<input_variable> inputs;
  std::vector<output_variable> outputs;
  std::vector<rule_block> rule_blocks;

  std::optional<std::size_t> find_input(std::string_view variable_name) const noexcept;
  std::optional<std::size_t> find_output(std::string_view variable_name) const noexcept;
  friend bool operator==(const system&, const system&) = default;
};

/// Checks what inference needs and parsing cannot see: at least one input and one output, unique
/// variable and term names, ranges with minimum <= maximum, resolutions >= 1, rules whose indices
/// are in range, a conjunction (disjunction) in every block with `and` (`or`) rules, an
/// implication and an aggregation for rules that conclude on an output with an integral
/// defuzzifier, and only the General activation. Throws `input_error` naming the offending part,
/// e.g. `OutputVariable steering: defuzzifier: resolution must be >= 1, got 0`.
void validate(const system& s);

}  // namespace gnp::fuzzy

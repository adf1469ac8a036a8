#pragma once
// Linguistic variables: a named range with terms. Units are whatever the system uses (degrees,
// centimetres, ...); the engine never converts them.

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/norm.hpp"
#include "fuzzy/term.hpp"

namespace gnp::fuzzy {

struct input_variable {
  std::string name;
  std::string description;
  bool enabled = true;  ///< a disabled input makes every proposition about it 0
  double minimum = 0.0;
  double maximum = 1.0;
  bool lock_range = false;  ///< clip values set on it to [minimum, maximum]
  std::vector<term> terms;

  /// Index of the term called `term_name`, or nothing.
  std::optional<std::size_t> find_term(std::string_view term_name) const noexcept;
  friend bool operator==(const input_variable&, const input_variable&) = default;
};

struct output_variable {
  std::string name;
  std::string description;
  bool enabled = true;  ///< a disabled output keeps its value and receives no activations
  double minimum = 0.0;
  double maximum = 1.0;
  bool lock_range = false;  ///< clip the defuzzified value to [minimum, maximum]
  /// Folds the activated terms (Mamdani); none is allowed for weighted defuzzifiers, where the
  /// activation degree of a term in a rule's condition is then the plain sum.
  std::optional<s_norm> aggregation = s_norm::maximum;
  std::optional<defuzzifier> defuzz = defuzzifier{};
  /// The value when no rule fires (NaN by default) ...
  double default_value = std::numeric_limits<double>::quiet_NaN();
  /// ... unless this is set and a previous value exists, which is then kept.
  bool lock_previous = false;
  std::vector<term> terms;

  std::optional<std::size_t> find_term(std::string_view term_name) const noexcept;
  /// Member-wise; a NaN default equals a NaN default.
  friend bool operator==(const output_variable& a, const output_variable& b) {
    const bool same_default =
        a.default_value == b.default_value ||
        (a.default_value != a.default_value && b.default_value != b.default_value);
    return same_default && a.name == b.name && a.description == b.description &&
           a.enabled == b.enabled && a.minimum == b.minimum && a.maximum == b.maximum &&
           a.lock_range == b.lock_range && a.aggregation == b.aggregation && a.defuzz == b.defuzz &&
           a.lock_previous == b.lock_previous && a.terms == b.terms;
  }
};

}  // namespace gnp::fuzzy

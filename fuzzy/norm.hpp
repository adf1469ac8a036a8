#pragma once
// T-norms (conjunction, implication) and S-norms (disjunction, aggregation) of fuzzylite 6.
//
//   Minimum              min(a, b)                 Maximum           max(a, b)
//   AlgebraicProduct     a b                       AlgebraicSum      a + b - a b
//   BoundedDifference    max(0, a + b - 1)         BoundedSum        min(1, a + b)
//   DrasticProduct       min(a, b) if max(a, b) = 1, else 0
//                                                  DrasticSum        max(a, b) if min(a, b) = 0,
//                                                                    else 1
//   EinsteinProduct      a b / (2 - (a + b - a b)) EinsteinSum       (a + b) / (1 + a b)
//   HamacherProduct      a b / (a + b - a b), 0 if a + b = 0
//                                                  HamacherSum       (a + b - 2ab) / (1 - ab),
//                                                                    1 if ab = 1
//   NilpotentMinimum     min(a, b) if a + b > 1, else 0
//                                                  NilpotentMaximum  max(a, b) if a + b < 1,
//                                                                    else 1
//                                                  NormalizedSum     (a + b) / max(1, a + b)
//                                                  UnboundedSum      a + b
//
// Comparisons use fuzzylite's 1e-6 tolerance; min and max ignore a NaN operand.

#include <cmath>
#include <optional>
#include <span>
#include <string_view>

#include "fuzzy/term.hpp"

namespace gnp::fuzzy {

enum class t_norm {
  minimum,
  algebraic_product,
  bounded_difference,
  drastic_product,
  einstein_product,
  hamacher_product,
  nilpotent_minimum,
};

enum class s_norm {
  maximum,
  algebraic_sum,
  bounded_sum,
  drastic_sum,
  einstein_sum,
  hamacher_sum,
  nilpotent_maximum,
  normalized_sum,
  unbounded_sum,
};

std::string_view to_string(t_norm n) noexcept;
std::string_view to_string(s_norm n) noexcept;
/// The norm named by its FLL class name ("Minimum", "AlgebraicSum", ...), or nothing.
std::optional<t_norm> parse_t_norm(std::string_view fll_name) noexcept;
std::optional<s_norm> parse_s_norm(std::string_view fll_name) noexcept;
std::span<const t_norm> all_t_norms() noexcept;
std::span<const s_norm> all_s_norms() noexcept;

/// fuzzylite's `Op::min` / `Op::max`: a NaN operand is ignored.
inline double nan_min(double a, double b) noexcept {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return a < b ? a : b;
}
inline double nan_max(double a, double b) noexcept {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return a > b ? a : b;
}

inline double compute(t_norm n, double a, double b) noexcept {
  switch (n) {
    case t_norm::minimum:
      return nan_min(a, b);
    case t_norm::algebraic_product:
      return a * b;
    case t_norm::bounded_difference:
      return nan_max(0.0, a + b - 1.0);
    case t_norm::drastic_product:
      return is_eq(nan_max(a, b), 1.0) ? nan_min(a, b) : 0.0;
    case t_norm::einstein_product:
      return (a * b) / (2.0 - (a + b - a * b));
    case t_norm::hamacher_product:
      return is_eq(a + b, 0.0) ? 0.0 : (a * b) / (a + b - a * b);
    case t_norm::nilpotent_minimum:
      return is_gt(a + b, 1.0) ? nan_min(a, b) : 0.0;
  }
  return 0.0;
}

inline double compute(s_norm n, double a, double b) noexcept {
  switch (n) {
    case s_norm::maximum:
      return nan_max(a, b);
    case s_norm::algebraic_sum:
      return a + b - (a * b);
    case s_norm::bounded_sum:
      return nan_min(1.0, a + b);
    case s_norm::drastic_sum:
      return is_eq(nan_min(a, b), 0.0) ? nan_max(a, b) : 1.0;
    case s_norm::einstein_sum:
      return (a + b) / (1.0 + a * b);
    case s_norm::hamacher_sum:
      return is_eq(a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
    case s_norm::nilpotent_maximum:
      return is_lt(a + b, 1.0) ? nan_max(a, b) : 1.0;
    case s_norm::normalized_sum:
      return (a + b) / nan_max(1.0, a + b);
    case s_norm::unbounded_sum:
      return a + b;
  }
  return 0.0;
}

}  // namespace gnp::fuzzy

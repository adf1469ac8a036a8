#pragma once
// Hedges of fuzzylite 6, which modify a membership degree x in a rule:
//
//   not        1 - x
//   very       x^2
//   somewhat   sqrt(x)
//   extremely  2 x^2 if x <= 0.5, else 1 - 2 (1 - x)^2
//   seldom     sqrt(x / 2) if x <= 0.5, else 1 - sqrt((1 - x) / 2)
//   any        1 (the proposition holds whatever the variable's value; takes no term)
//
// In `x is not very A` the hedges apply right to left: not(very(A(x))).

#include <cmath>
#include <optional>
#include <span>
#include <string_view>

#include "fuzzy/term.hpp"

namespace gnp::fuzzy {

enum class hedge { not_, very, somewhat, extremely, seldom, any };

/// The FLL keyword of a hedge ("not", "very", ...).
std::string_view to_string(hedge h) noexcept;
std::optional<hedge> parse_hedge(std::string_view keyword) noexcept;
std::span<const hedge> all_hedges() noexcept;

inline double apply(hedge h, double x) noexcept {
  switch (h) {
    case hedge::not_:
      return 1.0 - x;
    case hedge::very:
      return x * x;
    case hedge::somewhat:
      return std::sqrt(x);
    case hedge::extremely:
      return is_le(x, 0.5) ? 2.0 * x * x : (1.0 - 2.0 * (1.0 - x) * (1.0 - x));
    case hedge::seldom:
      return is_le(x, 0.5) ? std::sqrt(0.5 * x) : (1.0 - std::sqrt(0.5 * (1.0 - x)));
    case hedge::any:
      return 1.0;
  }
  return x;
}

}  // namespace gnp::fuzzy

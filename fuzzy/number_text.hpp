#pragma once
// Numbers as FLL, FLD and the JSON form write them: decimal text, or `nan`, `inf`, `-inf`.

#include <optional>
#include <string>
#include <string_view>

namespace gnp::fuzzy {

/// The number a whole token spells (leading `+` allowed; `nan`, `inf`, `-inf`), or nothing.
std::optional<double> parse_number(std::string_view token) noexcept;

/// The shortest text that reads back to exactly `x` (`nan`, `inf`, `-inf` for the specials).
std::string format_number(double x);

/// `x` with `decimals` digits after the point (fixed notation), as fuzzylite writes FLD values:
/// `nan`, `inf`, `-inf` for the specials, and a value that rounds to zero written as zero.
std::string format_fixed(double x, int decimals);

}  // namespace gnp::fuzzy

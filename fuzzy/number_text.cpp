#include "fuzzy/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <system_error>

namespace gnp::fuzzy {

std::optional<double> parse_number(std::string_view token) noexcept {
  if (token == "nan" || token == "-nan" || token == "+nan")
    return std::numeric_limits<double>::quiet_NaN();
  if (token == "inf" || token == "+inf") return std::numeric_limits<double>::infinity();
  if (token == "-inf") return -std::numeric_limits<double>::infinity();
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  // Words like "infinity" or "nan(...)" are not FLL numbers even if from_chars accepts them.
  if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  if (ec != std::errc()) return std::to_string(x);
  return std::string(buffer, end);
}

std::string format_fixed(double x, int decimals) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  // fuzzylite prints a value within 10^-decimals of zero as zero (no "-0.000").
  if (std::abs(x) < std::pow(10.0, -decimals)) x = 0.0;
  char buffer[512];
  const int n = std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  if (n < 0 || n >= static_cast<int>(sizeof buffer)) return format_number(x);
  return std::string(buffer, static_cast<std::size_t>(n));
}

}  // namespace gnp::fuzzy

#include "core/error.hpp"

#include <algorithm>
#include <string>

namespace gnp {

namespace {

/// Length of the UTF-8 sequence starting at s[i], or 0 when it is not a valid one.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c >= 0xE0 && c <= 0xEF)
    n = 3;
  else if (c >= 0xF0 && c <= 0xF4)
    n = 4;
  else
    return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  return n;
}

}  // namespace

std::string excerpt(std::string_view text, std::size_t max) {
  std::string out;
  out.reserve(std::min(text.size(), max) + 32);
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = 1;
    if (c >= 0x80) n = utf8_length(text, i);
    const std::size_t shown = n == 0 ? 1 : n;
    if (out.size() + shown > max) break;
    if (c < 0x20 || c == 0x7F || n == 0)
      out += '?';
    else
      out.append(text.substr(i, n));
    i += shown;
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes in all)";
  return out;
}

}  // namespace gnp

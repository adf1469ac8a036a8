#include "core/cbor_writer.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace gnp {

void cbor_writer::head(unsigned major, std::uint64_t value) {
  const auto type = static_cast<unsigned char>(major << 5);
  auto big_endian = [&](std::uint64_t v, int bytes) {
    for (int i = bytes - 1; i >= 0; --i)
      m_out += static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  if (value <= 0x17) {
    m_out += static_cast<char>(type | value);
  } else if (value <= 0xFF) {
    m_out += static_cast<char>(type | 0x18);
    big_endian(value, 1);
  } else if (value <= 0xFFFF) {
    m_out += static_cast<char>(type | 0x19);
    big_endian(value, 2);
  } else if (value <= 0xFFFFFFFF) {
    m_out += static_cast<char>(type | 0x1A);
    big_endian(value, 4);
  } else {
    m_out += static_cast<char>(type | 0x1B);
    big_endian(value, 8);
  }
}

void cbor_writer::string(std::string_view s) {
  head(3, s.size());
  m_out.append(s);
}

void cbor_writer::number(double x) {
  // As to_cbor writes a non-finite double: a half-precision NaN or infinity. (Where a document
  // holds null for one, as an individual's fitness, the caller writes null.)
  if (std::isnan(x)) {
    m_out.append("\xF9\x7E\x00", 3);
    return;
  }
  if (std::isinf(x)) {
    m_out.append(x > 0 ? std::string_view("\xF9\x7C\x00", 3) : std::string_view("\xF9\xFC\x00", 3));
    return;
  }
  const auto f = static_cast<float>(x);
  if (x >= static_cast<double>(std::numeric_limits<float>::lowest()) &&
      x <= static_cast<double>(std::numeric_limits<float>::max()) && static_cast<double>(f) == x) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    m_out += static_cast<char>(0xFA);
    for (int i = 3; i >= 0; --i)
      m_out += static_cast<char>((bits >> (8 * i)) & 0xFF);
  } else {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    m_out += static_cast<char>(0xFB);
    for (int i = 7; i >= 0; --i)
      m_out += static_cast<char>((bits >> (8 * i)) & 0xFF);
  }
}

void cbor_writer::document(const nlohmann::json& j) {
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(j);
  m_out.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

}  // namespace gnp

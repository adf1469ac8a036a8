#pragma once
// Writes CBOR as nlohmann's `to_cbor` encodes a document (definite lengths, the shortest integer
// heads, a double as a float32 when that is exact, `null` for NaN and infinities as the
// document holds them), without building the document. The interface is `json_writer`'s
// (core/json_io.hpp), with the element count of each object and array given up front, so one
// template writes a value in either format; objects' keys must come in ascending byte order, as
// nlohmann's objects keep them. Tests compare both paths byte for byte.

#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace gnp {

class cbor_writer {
 public:
  explicit cbor_writer(std::string& out) : m_out(out) {}

  void begin_object(std::size_t count) { head(5, count); }
  void end_object() {}
  void begin_array(std::size_t count) { head(4, count); }
  void end_array() {}
  void key(std::string_view k) { string(k); }

  void string(std::string_view s);
  void number(double x);
  template <std::integral T>
  requires(!std::same_as<T, bool>) void number(T x) {
    if constexpr (std::is_signed_v<T>) {
      if (x < 0) {
        head(1, static_cast<std::uint64_t>(-1 - static_cast<std::int64_t>(x)));
        return;
      }
    }
    head(0, static_cast<std::uint64_t>(x));
  }
  void boolean(bool b) { m_out += static_cast<char>(b ? 0xF5 : 0xF4); }
  void null() { m_out += static_cast<char>(0xF6); }
  /// A whole document, as `to_cbor` encodes it.
  void document(const nlohmann::json& j);
  /// A value already encoded (a document's `to_cbor` kept from an earlier call).
  void raw(std::string_view bytes) { m_out.append(bytes); }

 private:
  /// The initial bytes of a data item of major type `major` with argument `value`.
  void head(unsigned major, std::uint64_t value);

  std::string& m_out;
};

/// A type that writes itself through `cbor_writer`: `write_cbor(w, x)` (found by ADL) writes the
/// bytes of `nlohmann::json::to_cbor(nlohmann::json(x))`.
template <class T>
concept cbor_streamable = requires(cbor_writer& w, const T& x) {
  write_cbor(w, x);
};

/// Writes `x` through its `write_cbor` when it has one, otherwise through its nlohmann document.
template <class T>
void write_value(cbor_writer& w, const T& x) {
  if constexpr (cbor_streamable<T>)
    write_cbor(w, x);
  else
    w.document(nlohmann::json(x));
}

}  // namespace gnp

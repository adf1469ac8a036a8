#pragma once
// Reading and writing the JSON (and CBOR) files of a run.
//
// Configs may carry // and /* */ comments (`gnp config default` writes them). Everything gnp
// writes is canonical: object keys sorted, numbers in shortest round-trip form, so equal
// content gives equal bytes. Files are written atomically: a temporary file in the same folder,
// fsync, rename, fsync of the folder, so a crash leaves either the old file or the new one.

#include <concepts>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace gnp {

/// A nlohmann exception's message without its "[json.exception.type.N] " prefix.
std::string json_error_text(const nlohmann::json::exception& e);

/// Parses a JSON file (comments allowed); a missing file or a syntax error is an `input_error`
/// naming the file (and the byte offset of a syntax error).
nlohmann::json read_json_file(const std::filesystem::path& file);

/// Parses a JSON or CBOR file by extension (.cbor is binary); errors as `read_json_file`.
nlohmann::json read_document(const std::filesystem::path& file);
/// Parses `bytes`, the content of `file`, as `read_document` parses the file (for a caller that
/// also needs the bytes themselves).
nlohmann::json parse_document(const std::string& bytes, const std::filesystem::path& file);

/// Writes `content` to `file` atomically; throws std::runtime_error on an I/O failure.
void write_file_atomic(const std::filesystem::path& file, const std::string& content);
/// Writes each (name, content) into `dir` atomically, as `write_file_atomic` does, with one
/// durability barrier for all of them: every temporary file is written, then the file system
/// holding them is synced once (syncfs), then each is renamed into place and the directory is
/// synced. So a file that exists after a crash is complete, as with single writes, and a batch
/// costs about one sync instead of one per file. Throws std::runtime_error on an I/O failure,
/// leaving no temporary behind.
void write_files_atomic(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, const std::string*>>& files);
/// True for the name of the temporary file `write_file_atomic` writes before its rename
/// (".NAME.tmp"): one a failed write left behind is nobody's.
bool is_atomic_write_temporary(const std::string& file_name);

/// Flushes `file` (which exists) to the disk; throws std::runtime_error on an I/O failure.
void sync_file(const std::filesystem::path& file);

/// Pretty-printed canonical JSON with a trailing newline.
std::string dump_pretty(const nlohmann::json& j);

/// Reads a whole file; `input_error` naming the file if it cannot be opened.
std::string read_text_file(const std::filesystem::path& file);

/// Appends compact JSON text to a string without building a document. The bytes are exactly
/// those of nlohmann's `dump()` of the same document (doubles in its shortest round-trip form,
/// `-0.0`, and `null` for NaN and infinities; strings escaped as it escapes them), provided each
/// object's keys are written in ascending byte order, the order in which nlohmann's objects keep
/// them. A DOM costs an allocation per value, which is most of the time of writing a large
/// population; tests compare both paths byte for byte.
class json_writer {
 public:
  explicit json_writer(std::string& out) : m_out(out) {}

  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  /// With the element count, which `cbor_writer` needs and text does not: one template can
  /// write a value in both formats.
  void begin_object(std::size_t) { begin_object(); }
  void begin_array(std::size_t) { begin_array(); }
  /// The key of the next value; keys of one object must come in ascending order.
  void key(std::string_view k);

  void string(std::string_view s);
  void number(double x);
  template <std::integral T>
  requires(!std::same_as<T, bool>) void number(T x) {
    separate();
    if constexpr (std::is_signed_v<T>)
      append_integer(static_cast<std::int64_t>(x));
    else
      append_integer(static_cast<std::uint64_t>(x));
  }
  void boolean(bool b);
  void null();
  /// A whole document, written as nlohmann writes it (for the small, irregular parts).
  void document(const nlohmann::json& j);
  /// A value already written as text (a document's `dump()` kept from an earlier call).
  void raw(std::string_view text) {
    separate();
    m_out.append(text);
  }

 private:
  void separate() {
    if (m_comma) m_out += ',';
    m_comma = true;
  }
  void open(char c) {
    separate();
    m_out += c;
    m_comma = false;
  }
  void close(char c) {
    m_out += c;
    m_comma = true;
  }
  void append_integer(std::int64_t x);
  void append_integer(std::uint64_t x);
  void append_string(std::string_view s);

  std::string& m_out;
  bool m_comma = false;  ///< a value precedes at this level, so the next one needs a comma
};

/// A type that writes itself through `json_writer`: `write_json(w, x)` (found by ADL) writes the
/// bytes of `nlohmann::json(x).dump()`.
template <class T>
concept json_streamable = requires(json_writer& w, const T& x) {
  write_json(w, x);
};

/// Writes `x` through its `write_json` when it has one, otherwise through its nlohmann document.
template <class T>
void write_value(json_writer& w, const T& x) {
  if constexpr (json_streamable<T>)
    write_json(w, x);
  else
    w.document(nlohmann::json(x));
}

/// Shortest decimal text that parses back to the same double ("nan", "inf", "-inf" for the
/// non-finite ones), for CSV files that must compare byte for byte.
std::string format_double(double x);
/// Appends `format_double(x)` to `out`.
void append_double(std::string& out, double x);

}  // namespace gnp

#pragma once
// Errors that cross the framework's boundary.
//
// `input_error` is bad input from the user: a config field, a checkpoint, an FLL file or a
// command-line flag. The command line prints its message alone and exits with status 2, so the
// message must name what is wrong and where: `evolution.population_size: must be >= 2, got 0`.
// Everything else (a bug, an I/O failure, a fitness function that throws) is a runtime error.

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace gnp {

/// `text` as a message may show it: bytes that are not printable (control bytes, broken UTF-8)
/// become '?', and text longer than `max` bytes is cut at a character boundary, the cut said
/// with the full length, so a 3 MB key or a binary file never reaches the terminal whole.
std::string excerpt(std::string_view text, std::size_t max);

class input_error : public std::runtime_error {
 public:
  /// Longest location and description a message shows (see excerpt).
  static constexpr std::size_t max_where = 240, max_detail = 480;

  /// `where` is a field path (`stop.generations`), a file (`runs/a/config.json`) or both
  /// (`runs/a/config.json: seed`); `what` says what is wrong, with the offending value. Both
  /// are shown through `excerpt`: input that reaches a message is the user's, of any size.
  input_error(const std::string& where, const std::string& what)
      : input_error(excerpt(where, max_where), excerpt(what, max_detail), 0) {}

  const std::string& where() const noexcept { return m_where; }
  const std::string& detail() const noexcept { return m_detail; }

  /// The same error with `prefix` put in front of its location, for errors raised deep inside a
  /// nested structure and re-thrown by the owner that knows the outer path.
  input_error nested(const std::string& prefix) const {
    if (m_where.empty()) return input_error(prefix, m_detail);
    const bool index = !m_where.empty() && m_where.front() == '[';
    return input_error(prefix + (index ? "" : ".") + m_where, m_detail);
  }

  /// The same error located in `file`: `file: where: detail`.
  input_error in_file(const std::string& file) const {
    return input_error(file + (m_where.empty() ? "" : ": " + m_where), m_detail);
  }

 private:
  input_error(std::string where, std::string what, int)
      : std::runtime_error(where.empty() ? what : where + ": " + what),
        m_where(std::move(where)),
        m_detail(std::move(what)) {}

  std::string m_where;
  std::string m_detail;
};

/// Joins a parent path and a key the way messages print them: `a.b`, `a[3]`.
inline std::string join_path(const std::string& parent, const std::string& key) {
  if (parent.empty()) return key;
  return parent + "." + key;
}
inline std::string join_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

}  // namespace gnp

#pragma once
// Appends rows to a file (RUN/stats.csv, RUN/timing.csv) through one open descriptor and a
// buffer, so that a generation costs no open, seek and close: with a fitness of microseconds
// those system calls were a tenth of a generation.
//
// Rows reach the file at `flush`, which the checkpoint stage calls before it hands a state to
// its writer (a checkpoint names a length of stats.csv, and those bytes must be in the file,
// then on the disk, before the checkpoint is), at the end of a run, and on their own once the
// buffer holds `max_buffered` bytes or `max_delay` has passed since the last flush, so that a
// reader following the file sees it grow. Rows still buffered when the process dies are rows of
// generations after the newest checkpoint, which a resume cuts anyway.

#include <chrono>
#include <filesystem>
#include <string>
#include <string_view>

namespace gnp {

class file_appender {
 public:
  static constexpr std::size_t max_buffered = 64 * 1024;
  static constexpr std::chrono::milliseconds max_delay{250};

  file_appender() = default;
  /// Opens `file` for appending (created when missing); throws std::runtime_error naming it.
  explicit file_appender(const std::filesystem::path& file);
  file_appender(const file_appender&) = delete;
  file_appender& operator=(const file_appender&) = delete;
  file_appender(file_appender&& other) noexcept;
  file_appender& operator=(file_appender&& other) noexcept;
  /// Flushes what is buffered (a failure then is lost: call flush to see it).
  ~file_appender();

  bool is_open() const noexcept { return m_fd >= 0; }
  const std::filesystem::path& path() const noexcept { return m_path; }

  /// Buffers `text`; may flush (see above). Throws std::runtime_error on a write failure.
  void append(std::string_view text);
  /// The buffer to append to directly (then call `appended`), for rows formatted in place.
  std::string& buffer() noexcept { return m_buffer; }
  void appended();
  /// Writes the buffer to the file; throws std::runtime_error naming the file on a failure.
  void flush();
  void close();

 private:
  void close_quietly() noexcept;

  int m_fd = -1;
  std::filesystem::path m_path;
  std::string m_buffer;
  std::chrono::steady_clock::time_point m_last_flush{};
};

}  // namespace gnp

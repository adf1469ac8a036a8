#include "core/file_appender.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace gnp {

file_appender::file_appender(const std::filesystem::path& file)
    : m_path(file), m_last_flush(std::chrono::steady_clock::now()) {
  m_fd = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (m_fd < 0)
    throw std::runtime_error("cannot open " + file.string() +
                             " for appending: " + std::strerror(errno));
  m_buffer.reserve(max_buffered);
}

file_appender::file_appender(file_appender&& other) noexcept
    : m_fd(std::exchange(other.m_fd, -1)),
      m_path(std::move(other.m_path)),
      m_buffer(std::move(other.m_buffer)),
      m_last_flush(other.m_last_flush) {}

file_appender& file_appender::operator=(file_appender&& other) noexcept {
  if (this != &other) {
    close_quietly();
    m_fd = std::exchange(other.m_fd, -1);
    m_path = std::move(other.m_path);
    m_buffer = std::move(other.m_buffer);
    m_last_flush = other.m_last_flush;
  }
  return *this;
}

file_appender::~file_appender() {
  close_quietly();
}

void file_appender::close_quietly() noexcept {
  if (m_fd < 0) return;
  try {
    flush();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor cannot report it
  }
  ::close(m_fd);
  m_fd = -1;
}

void file_appender::append(std::string_view text) {
  m_buffer.append(text);
  appended();
}

void file_appender::appended() {
  if (m_buffer.size() >= max_buffered ||
      std::chrono::steady_clock::now() - m_last_flush >= max_delay)
    flush();
}

void file_appender::flush() {
  m_last_flush = std::chrono::steady_clock::now();
  if (m_fd < 0 || m_buffer.empty()) return;
  std::size_t done = 0;
  while (done < m_buffer.size()) {
    const ssize_t n = ::write(m_fd, m_buffer.data() + done, m_buffer.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      // What was written stays written; the rest is kept for a retry.
      m_buffer.erase(0, done);
      throw std::runtime_error("cannot append to " + m_path.string() + ": " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  m_buffer.clear();
}

void file_appender::close() {
  if (m_fd < 0) return;
  flush();
  ::close(m_fd);
  m_fd = -1;
}

}  // namespace gnp

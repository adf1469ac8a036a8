#include "core/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/error.hpp"

namespace gnp {

namespace {

std::string holder_of(int fd) {
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string text = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
    text.pop_back();
  // The file is ours to write, but say nothing odd if someone else wrote into it.
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  return text.empty() ? std::string("another process") : text;
}

}  // namespace

run_lock::run_lock(const std::filesystem::path& dir, const std::string& command) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw input_error(dir.string(), "cannot create the directory: " + ec.message());
  const std::filesystem::path file = dir / "lock";
  m_fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (m_fd < 0)
    throw input_error(file.string(),
                      std::string("cannot open the lock file: ") + std::strerror(errno));
  while (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int err = errno;
    std::string holder = err == EWOULDBLOCK ? holder_of(m_fd) : std::string();
    ::close(m_fd);
    m_fd = -1;
    if (err == EWOULDBLOCK)
      throw input_error(dir.string(), "is in use by " + holder +
                                          "; wait for it to end, or stop it (a resume continues "
                                          "where it stopped)");
    throw input_error(file.string(), std::string("cannot lock: ") + std::strerror(err));
  }
  const std::string me = "process " + std::to_string(::getpid()) + " (" + command + ")\n";
  // What the file says is a courtesy for the next process; the lock holds without it.
  if (::ftruncate(m_fd, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(m_fd, me.data(), me.size(), 0);
  }
}

run_lock::~run_lock() {
  if (m_fd >= 0) ::close(m_fd);
}

}  // namespace gnp

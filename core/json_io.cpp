#include "core/json_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"

namespace gnp {

std::string read_text_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw input_error(file.string(), "is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw input_error(file.string(), "cannot open file");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string json_error_text(const nlohmann::json::exception& e) {
  // nlohmann prefixes its messages with "[json.exception.parse_error.101] ".
  std::string text = e.what();
  if (text.rfind("[json.exception.", 0) == 0) {
    const auto end = text.find("] ");
    if (end != std::string::npos) text.erase(0, end + 2);
  }
  return text;
}

namespace {

nlohmann::json parse_json_text(const std::string& text, const std::filesystem::path& file) {
  try {
    return nlohmann::json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::exception& e) {
    // Syntax errors, and numbers no double holds (1e400).
    throw input_error(file.string(), "not valid JSON: " + json_error_text(e));
  }
}

}  // namespace

nlohmann::json read_json_file(const std::filesystem::path& file) {
  return parse_json_text(read_text_file(file), file);
}

nlohmann::json parse_document(const std::string& bytes, const std::filesystem::path& file) {
  if (file.extension() != ".cbor") return parse_json_text(bytes, file);
  try {
    return nlohmann::json::from_cbor(bytes);
  } catch (const nlohmann::json::exception& e) {
    throw input_error(file.string(), "not valid CBOR: " + json_error_text(e));
  }
}

nlohmann::json read_document(const std::filesystem::path& file) {
  return parse_document(read_text_file(file), file);
}

namespace {

[[noreturn]] void io_failure(const std::string& what, const std::filesystem::path& p) {
  throw std::runtime_error(what + " " + p.string() + ": " + std::strerror(errno));
}

void fsync_path(const std::filesystem::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags);
  if (fd < 0) io_failure("cannot open", p);
  if (::fsync(fd) != 0) {
    ::close(fd);
    io_failure("cannot fsync", p);
  }
  ::close(fd);
}

}  // namespace

namespace {
// Writes all of `data`, retrying partial writes and EINTR; false with errno set on a failure.
bool write_all(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// A half-written temporary is nobody's, and on a full disk it is what keeps the next write
// failing: it goes before the failure is reported (with the write's errno).
[[noreturn]] void fail_and_remove(int fd, const char* what, const std::filesystem::path& tmp) {
  const int err = errno;
  ::close(fd);
  ::unlink(tmp.c_str());
  errno = err;
  io_failure(what, tmp);
}
}  // namespace

void write_file_atomic(const std::filesystem::path& file, const std::string& content) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  const std::filesystem::path tmp = dir / ("." + file.filename().string() + ".tmp");
  // is_atomic_write_temporary recognises this name.
  {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) io_failure("cannot create", tmp);
    if (!write_all(fd, content)) fail_and_remove(fd, "cannot write", tmp);
    if (::fsync(fd) != 0) fail_and_remove(fd, "cannot fsync", tmp);
    ::close(fd);
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    errno = err;
    io_failure("cannot rename to", file);
  }
  fsync_path(dir, O_RDONLY | O_DIRECTORY);
}

void write_files_atomic(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, const std::string*>>& files) {
  if (files.empty()) return;
  if (files.size() == 1) {
    write_file_atomic(dir / files.front().first, *files.front().second);
    return;
  }
  std::vector<std::filesystem::path> tmps;
  tmps.reserve(files.size());
  auto remove_all = [&] {
    for (const auto& t : tmps)
      ::unlink(t.c_str());
  };
  for (const auto& [name, content] : files) {
    const std::filesystem::path tmp = dir / ("." + name + ".tmp");
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int err = errno;
      remove_all();
      errno = err;
      io_failure("cannot create", tmp);
    }
    tmps.push_back(tmp);
    if (!write_all(fd, *content)) {
      const int err = errno;
      ::close(fd);
      remove_all();
      errno = err;
      io_failure("cannot write", tmp);
    }
    ::close(fd);
  }
  // One barrier for the whole batch: a sync per file would make each checkpoint of a fast run
  // wait for its own journal commit, and the writer could not keep up with the loop.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0 || ::syncfs(dfd) != 0) {
    const int err = errno;
    if (dfd >= 0) ::close(dfd);
    remove_all();
    errno = err;
    io_failure("cannot sync the file system of", dir);
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::filesystem::path file = dir / files[k].first;
    if (std::rename(tmps[k].c_str(), file.c_str()) != 0) {
      const int err = errno;
      ::close(dfd);
      for (std::size_t j = k; j < tmps.size(); ++j)
        ::unlink(tmps[j].c_str());
      errno = err;
      io_failure("cannot rename to", file);
    }
  }
  if (::fsync(dfd) != 0) {
    ::close(dfd);
    io_failure("cannot fsync", dir);
  }
  ::close(dfd);
}

bool is_atomic_write_temporary(const std::string& file_name) {
  return file_name.size() > 5 && file_name.front() == '.' && file_name.ends_with(".tmp");
}

void sync_file(const std::filesystem::path& file) {
  fsync_path(file, O_RDONLY);
}

std::string dump_pretty(const nlohmann::json& j) {
  return j.dump(2) + "\n";
}

void json_writer::key(std::string_view k) {
  separate();
  append_string(k);
  m_out += ':';
  m_comma = false;
}

void json_writer::string(std::string_view s) {
  separate();
  append_string(s);
}

void json_writer::append_string(std::string_view s) {
  // Printable ASCII other than the quote and the backslash is copied as is by nlohmann too;
  // anything else (escapes, UTF-8, invalid bytes) goes through nlohmann, so its escaping and its
  // refusal of invalid UTF-8 stay the same.
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x80 || c == '"' || c == '\\') {
      m_out += nlohmann::json(std::string(s)).dump();
      return;
    }
  }
  m_out += '"';
  m_out += s;
  m_out += '"';
}

void json_writer::number(double x) {
  separate();
  if (!std::isfinite(x)) {
    m_out += "null";
    return;
  }
  // nlohmann's own Grisu2 formatting, so the bytes match dump(); it needs at most 25 chars.
  std::array<char, 64> buf{};
  const char* end = ::nlohmann::detail::to_chars(buf.data(), buf.data() + buf.size(), x);
  m_out.append(buf.data(), static_cast<std::size_t>(end - buf.data()));
}

void json_writer::append_integer(std::int64_t x) {
  std::array<char, 24> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  m_out.append(buf.data(), static_cast<std::size_t>(res.ptr - buf.data()));
}

void json_writer::append_integer(std::uint64_t x) {
  std::array<char, 24> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  m_out.append(buf.data(), static_cast<std::size_t>(res.ptr - buf.data()));
}

void json_writer::boolean(bool b) {
  separate();
  m_out += b ? "true" : "false";
}

void json_writer::null() {
  separate();
  m_out += "null";
}

void json_writer::document(const nlohmann::json& j) {
  separate();
  m_out += j.dump();
}

std::string format_double(double x) {
  std::string out;
  append_double(out, x);
  return out;
}

void append_double(std::string& out, double x) {
  if (std::isnan(x)) {
    out += "nan";
  } else if (std::isinf(x)) {
    out += x > 0 ? "inf" : "-inf";
  } else {
    std::array<char, 64> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), x);
    out.append(buf.data(), res.ptr);
  }
}

}  // namespace gnp

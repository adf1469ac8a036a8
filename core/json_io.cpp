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
    std::size_t done = 0;
    while (done < content.size()) {
      const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        fail_and_remove(fd, "cannot write", tmp);
      }
      done += static_cast<std::size_t>(n);
    }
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
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), res.ptr);
}

}  // namespace gnp

#include "core/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace gnp {

progress_line::progress_line(std::string label, std::uint64_t total, bool quiet)
    : m_label(std::move(label)),
      m_total(total),
      m_active(!quiet && ::isatty(STDERR_FILENO) == 1),
      m_start(std::chrono::steady_clock::now()),
      m_last(m_start) {}

progress_line::~progress_line() {
  finish();
}

std::string format_duration(double seconds) {
  if (!(seconds >= 0)) return "?";
  auto s = static_cast<long long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%llds", s);
  return buf;
}

void progress_line::update(std::uint64_t done, const std::string& fields, std::uint64_t work_done,
                           bool force) {
  if (!m_active) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - m_last < std::chrono::milliseconds(100)) return;
  m_last = now;
  const double elapsed = std::chrono::duration<double>(now - m_start).count();
  const double rate = elapsed > 0 ? static_cast<double>(work_done) / elapsed : 0.0;
  std::string eta = "?";
  if (m_total > 0 && done > 0 && done <= m_total)
    eta =
        format_duration(elapsed / static_cast<double>(done) * static_cast<double>(m_total - done));
  std::fprintf(stderr, "\r\033[K%s %llu/%llu  %s  %.0f evals/s  ETA %s", m_label.c_str(),
               static_cast<unsigned long long>(done), static_cast<unsigned long long>(m_total),
               fields.c_str(), rate, eta.c_str());
  std::fflush(stderr);
  m_drawn = true;
}

void progress_line::finish() {
  if (m_drawn) std::fputc('\n', stderr);
  m_drawn = false;
}

}  // namespace gnp

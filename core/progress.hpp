#pragma once
// The progress line of long work: generation, best, mean, evaluations per second and ETA,
// redrawn in place on a terminal, silent when standard error is not a terminal or when quiet.

#include <chrono>
#include <cstdint>
#include <string>

namespace gnp {

class progress_line {
 public:
  /// `total` is the expected number of steps (generations); 0 when unknown.
  progress_line(std::string label, std::uint64_t total, bool quiet);
  ~progress_line();

  /// Redraws the line; at most ~10 times a second unless `force`.
  void update(std::uint64_t done, const std::string& fields, std::uint64_t work_done,
              bool force = false);
  /// Ends the line (a newline) if anything was drawn.
  void finish();

  bool active() const noexcept { return m_active; }

 private:
  std::string m_label;
  std::uint64_t m_total;
  bool m_active;
  bool m_drawn = false;
  std::chrono::steady_clock::time_point m_start, m_last;
};

/// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace gnp

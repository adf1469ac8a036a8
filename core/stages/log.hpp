#pragma once
// Stage `log`: summarises the evaluated generation and appends its row to RUN/stats.csv, the
// run's statistics history (the checkpoint keeps only the newest row and the file's length). In
// an engine the row goes to the engine's open appender (core/file_appender.hpp), which the
// checkpoint stage flushes before a checkpoint that counts the row is written.

#include <fstream>

#include "core/stage.hpp"

namespace gnp {

template <Genome G>
class log_stage final : public stage<G> {
 public:
  void run(engine_state<G>& s) override {
    const double best_so_far = s.best ? s.best->fitness : std::numeric_limits<double>::quiet_NaN();
    s.last_stats = summarize(s.pop, s.generation, s.evaluations, best_so_far, m_scratch);
    if (s.stats_out != nullptr) {
      std::string& out = s.stats_out->buffer();
      const std::size_t before = out.size();
      append_stats_csv_row(out, *s.last_stats);
      s.stats_csv_bytes += out.size() - before;
      s.stats_out->appended();
      return;
    }
    const std::string row = stats_csv_row(*s.last_stats);
    s.stats_csv_bytes += row.size();
    if (s.settings == nullptr || s.settings->dir.empty()) return;
    std::ofstream out(s.settings->dir / "stats.csv", std::ios::app);
    out << row;
    if (!out)
      throw std::runtime_error("cannot append to " + (s.settings->dir / "stats.csv").string());
  }

 private:
  summary_scratch m_scratch;
};

}  // namespace gnp

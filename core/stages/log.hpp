#pragma once
// Stage `log`: summarises the evaluated generation into the statistics history and appends the
// row to RUN/stats.csv.

#include <fstream>

#include "core/stage.hpp"

namespace gnp {

template <Genome G>
class log_stage final : public stage<G> {
 public:
  void run(engine_state<G>& s) override {
    const double best_so_far = s.best ? s.best->fitness : std::numeric_limits<double>::quiet_NaN();
    s.history.push_back(summarize(s.pop, s.generation, s.evaluations, best_so_far));
    if (s.settings == nullptr || s.settings->dir.empty()) return;
    std::ofstream out(s.settings->dir / "stats.csv", std::ios::app);
    out << stats_csv_row(s.history.back());
    if (!out)
      throw std::runtime_error("cannot append to " + (s.settings->dir / "stats.csv").string());
  }
};

}  // namespace gnp

// `gnp bench --suite sim`: control steps per second of the simulator with sensors and the
// `pursue` controller, on one thread per substep setting and on each requested thread count.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "core/bench_suite.hpp"
#include "sim/controllers/pursue.hpp"
#include "sim/episode.hpp"
#include "sim/scenarios/random.hpp"

namespace gnp::sim {
namespace {

using clock_type = std::chrono::steady_clock;

constexpr std::uint64_t steps_per_episode = 20000;

// One measurement: whole episodes on `threads` threads until `min_seconds` have passed.
double steps_per_second(int substeps, int threads, double min_seconds, std::uint64_t& episode) {
  world_def def;
  def.substeps = substeps;
  episode_options options;
  options.steps = steps_per_episode;
  const random_scenario sc(def, 0.05, 0.3);
  const pursue_controller proto(0.6, 0.3, 20.0, 90.0);
  std::uint64_t steps = 0;
  const auto start = clock_type::now();
  double elapsed = 0.0;
  do {
    const std::uint64_t batch = static_cast<std::uint64_t>(threads) * 2;
    const auto results = run_episodes(def, options, sc, proto, 1, episode, batch, threads);
    episode += batch;
    for (const auto& m : results)
      steps += m.steps;
    elapsed = std::chrono::duration<double>(clock_type::now() - start).count();
  } while (elapsed < min_seconds);
  return static_cast<double>(steps) / elapsed;
}

nlohmann::json run_suite(const bench_options& opt, std::ostream& table) {
  std::vector<int> threads = opt.threads;
  if (threads.empty()) {
    const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    for (int t = 1; t <= hw; ++t)
      threads.push_back(t);
  }
  const double min_seconds = opt.quick ? 0.02 : opt.min_seconds;
  const int repetitions = opt.quick ? 1 : std::max(1, opt.repetitions);
  nlohmann::json results = nlohmann::json::array();
  char line[160];
  std::snprintf(line, sizeof line, "%-8s %-8s %16s %16s %12s\n", "threads", "substeps",
                "steps/s median", "steps/s max", "ns/step/core");
  table << line;
  std::uint64_t episode = 0;
  for (const int substeps : {1, 4}) {
    for (const int t : threads) {
      if (substeps != 1 && t != threads.front()) continue;
      std::vector<double> rates;
      for (int r = 0; r < repetitions; ++r)
        rates.push_back(steps_per_second(substeps, t, min_seconds, episode));
      const double med = median(rates);
      const double best = *std::max_element(rates.begin(), rates.end());
      const double ns_per_step_core = 1e9 * t / med;
      std::snprintf(line, sizeof line, "%-8d %-8d %16.4g %16.4g %12.1f\n", t, substeps, med, best,
                    ns_per_step_core);
      table << line;
      results.push_back({{"threads", t},
                         {"substeps", substeps},
                         {"controller", "pursue"},
                         {"scenario", "random"},
                         {"steps_per_second_median", med},
                         {"steps_per_second_max", best},
                         {"ns_per_step_per_core", ns_per_step_core},
                         {"repetitions", repetitions}});
    }
  }
  return {{"suite", "sim"},
          {"target_steps_per_second_per_core", 1e7},
          {"steps_per_episode", steps_per_episode},
          {"results", results}};
}

[[maybe_unused]] const bool sim_bench_suite_registered = [] {
  add_bench_suite({"sim",
                   "simulator control steps per second with sensors and the pursue controller",
                   run_suite});
  return true;
}();

}  // namespace
}  // namespace gnp::sim

// `gnp bench --suite islands`: generation throughput of the in-process island model with 1 and
// 2 islands (one evaluation thread each), the same population per island, a CPU-bound fitness.
// Figures are whole-run evaluations per second, so they include migration, the collective stop
// decisions and the manifests.

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iomanip>

#include "core/bench_suite.hpp"
#include "core/experiment.hpp"
#include "core/islands/island_runner.hpp"
#include "core/json_io.hpp"

namespace gnp {
namespace {

double run_seconds(std::size_t islands, int generations, int cost_iterations) {
  const nlohmann::json raw = {
      {"seed", 1},
      {"population_size", 100},
      {"genome", {{"id", "real-vector"}, {"params", {{"dimension", 30}}}}},
      {"problem", {{"id", "rastrigin"}, {"params", {{"cost_iterations", cost_iterations}}}}},
      {"stop", {{"generations", generations}}},
      {"checkpoint", {{"keep_last", 3}, {"keep_every", 0}}},
      {"islands", {{"count", islands}, {"migration_interval", 2}, {"migrants", 2}}}};
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("gnp-bench-islands-" + std::to_string(::getpid()) + "-" + std::to_string(islands));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "checkpoints");
  const auto resolved = resolve_config(raw);
  write_file_atomic(dir / "config.json", dump_pretty(resolved));
  run_request req;
  req.settings.dir = dir;
  req.settings.quiet = true;
  req.threads = 1;
  const auto t0 = std::chrono::steady_clock::now();
  run_islands_in_process(resolved, req);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::filesystem::remove_all(dir);
  return s;
}

nlohmann::json run_islands_suite(const bench_options& o, std::ostream& table) {
  const int generations = o.quick ? 3 : 20;
  const int cost = 2000;
  const int reps = o.quick ? 1 : std::max(1, std::min(o.repetitions, 3));
  nlohmann::json rows = nlohmann::json::array();
  table << "Island model, in process: population 100 per island, 1 evaluation thread per island,\n"
        << generations << " generations, rastrigin with cost_iterations " << cost
        << ", migration every 2 generations; median of " << reps << " runs\n"
        << "  islands   evals/s   speedup\n";
  double base = 0;
  for (const std::size_t k : {std::size_t{1}, std::size_t{2}}) {
    std::vector<double> seconds;
    for (int r = 0; r < reps; ++r)
      seconds.push_back(run_seconds(k, generations, cost));
    // 100 initial evaluations, then 98 a generation (2 elites), per island.
    const double evaluations = static_cast<double>(k) * (100.0 + 98.0 * (generations - 1));
    const double rate = evaluations / median(seconds);
    if (base == 0) base = rate;
    rows.push_back({{"islands", k},
                    {"evaluations_per_s", rate},
                    {"speedup", rate / base},
                    {"median_seconds", median(seconds)}});
    table << "  " << std::setw(7) << k << std::setw(10) << std::fixed << std::setprecision(0)
          << rate << std::setw(10) << std::setprecision(2) << rate / base << "\n";
  }
  return {{"throughput", rows}, {"cost_iterations", cost}, {"generations", generations}};
}

[[maybe_unused]] const bool islands_bench_suite_registered = [] {
  add_bench_suite({"islands", "island model throughput with 1 and 2 islands", run_islands_suite});
  return true;
}();

}  // namespace
}  // namespace gnp

// `gnp bench --suite framework`: the engine's own cost per generation, and how evaluation
// throughput scales with threads. Both run the real engine, in a temporary run directory, and
// read the per-stage times it records in timing.csv.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>

#include "core/bench_suite.hpp"
#include "core/experiment.hpp"
#include "core/genomes/real_vector.hpp"
#include "core/json_io.hpp"
#include "core/parallel.hpp"
#include "core/problems/benchmark_functions.hpp"

namespace gnp {
namespace {

nlohmann::json bench_config(const nlohmann::json& problem, int population, int generations) {
  return {{"seed", 1},
          {"population_size", population},
          {"genome", {{"id", "real-vector"}, {"params", {{"dimension", 30}}}}},
          {"problem", problem},
          {"pipeline", nlohmann::json::parse(R"([
             {"id": "evaluate"}, {"id": "log"}, {"id": "checkpoint"},
             {"id": "select", "params": {"tournament_size": 6}},
             {"id": "vary", "params": {"elites": 1, "mutation_offspring": 100,
                                       "crossover": "sbx", "mutation": "polynomial"}}])")},
          {"stop", {{"generations", generations}}},
          {"checkpoint", {{"keep_last", 2}, {"keep_every", 0}}}};
}

/// Runs the engine and returns the per-stage seconds of every generation but the first.
/// Per-stage seconds of every generation but the first, which warms caches up.
std::vector<std::map<std::string, double>> timed_run(const nlohmann::json& raw, int threads) {
  auto rows = run_timed_experiment(raw, threads, "framework");
  if (rows.size() > 1) rows.erase(rows.begin());
  return rows;
}

int calibrate_iterations(double target_seconds) {
  real_vector g;
  g.values.assign(30, 0.5);
  for (int iterations = 16;; iterations *= 2) {
    benchmark_function_problem p(benchmark_function::rastrigin, 30, iterations);
    const auto t0 = std::chrono::steady_clock::now();
    const int reps = 50;
    for (int i = 0; i < reps; ++i)
      p.evaluate(g, {});
    const double per =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps;
    if (per >= target_seconds / 4 || iterations > (1 << 24))
      return std::max(1, static_cast<int>(iterations * target_seconds / per));
  }
}

nlohmann::json run_framework_suite(const bench_options& o, std::ostream& table) {
  nlohmann::json out;
  const int population = 300;
  const int generations = o.quick ? 4 : 30;

  // 1. Overhead with a fitness that costs nothing.
  std::map<std::string, std::vector<double>> per_stage;
  for (int rep = 0; rep < (o.quick ? 1 : o.repetitions); ++rep)
    for (const auto& row : timed_run(bench_config("noop", population, generations), 1))
      for (const auto& [k, v] : row)
        if (k != "generation") per_stage[k].push_back(v);
  nlohmann::json overhead;
  table << "Framework overhead per generation (population " << population
        << ", no-op fitness, 1 thread), median over generations:\n";
  for (const auto& [k, v] : per_stage) {
    const double med = median(v);
    overhead[k] = med;
    table << "  " << std::left << std::setw(16) << k << std::right << std::setw(10) << std::fixed
          << std::setprecision(1) << med * 1e6 << " us\n";
  }
  // With a fitness that costs nothing, the checkpoint stage mostly waits for the previous
  // generation's background write (fsync-bound); with a real fitness that write overlaps the
  // evaluation. So the CPU overhead is select + vary + log, and the checkpoint is shown apart.
  const double cpu_s = median(per_stage.at("select_s")) + median(per_stage.at("vary_s")) +
                       median(per_stage.at("log_s"));
  overhead["select_vary_log_per_generation_s"] = cpu_s;
  overhead["select_vary_log_per_individual_us"] = cpu_s / population * 1e6;
  overhead["checkpoint_per_generation_s"] = median(per_stage.at("checkpoint_s"));
  table << "  select + vary + log: " << std::setprecision(2) << cpu_s / population * 1e6
        << " us per individual per generation\n"
        << "  checkpoint (snapshot + wait for the previous background write): "
        << std::setprecision(1) << median(per_stage.at("checkpoint_s")) * 1e3 << " ms\n";
  out["overhead"] = overhead;

  // 2. Evaluation scaling with a CPU-bound fitness of about 100 us.
  const int iterations = calibrate_iterations(100e-6);
  const nlohmann::json problem = {{"id", "rastrigin"},
                                  {"params", {{"cost_iterations", iterations}}}};
  std::vector<int> threads = o.threads;
  if (threads.empty())
    for (int t = 1; t <= static_cast<int>(std::max(1U, std::thread::hardware_concurrency())); ++t)
      threads.push_back(t);
  nlohmann::json scaling = nlohmann::json::array();
  double base = 0;
  table << "\nEvaluation scaling (population " << population
        << ", synthetic fitness ~100 us, whole engine with checkpoints written in the "
           "background, median evaluate time per generation):\n"
        << "  threads   evals/s    speedup  efficiency  framework share of generation\n";
  for (const int t : threads) {
    std::vector<double> eval_s, total_s;
    for (int rep = 0; rep < (o.quick ? 1 : 3); ++rep)
      for (const auto& row : timed_run(bench_config(problem, population, o.quick ? 3 : 10), t)) {
        eval_s.push_back(row.at("evaluate_s"));
        total_s.push_back(row.at("total_s"));
      }
    // Every generation after the first evaluates the 299 non-elite individuals.
    const double rate = (population - 1) / median(eval_s);
    if (base == 0) base = rate / t;  // per-thread rate of the first row
    const double speedup = rate / (base * threads.front());
    const double share = median(eval_s) / median(total_s);
    scaling.push_back({{"threads", t},
                       {"evaluations_per_s", rate},
                       {"speedup", speedup},
                       {"efficiency", speedup / t * threads.front()},
                       {"evaluate_share_of_generation", share},
                       {"framework_share_of_generation", 1.0 - share}});
    table << "  " << std::setw(7) << t << std::setw(11) << std::setprecision(0) << rate
          << std::setw(10) << std::setprecision(2) << speedup << std::setw(11)
          << speedup / t * threads.front() << std::setw(12) << std::setprecision(1)
          << (1.0 - share) * 100 << " %\n";
  }
  out["scaling"] = scaling;
  out["synthetic_fitness_iterations"] = iterations;

  // 3. The parallel evaluator alone: the same 300 evaluations with no checkpoint writer
  // competing for the cores, which is how evaluation itself scales.
  const benchmark_function_problem cpu(benchmark_function::rastrigin, 30,
                                       static_cast<int>(iterations));
  nlohmann::json evaluator = nlohmann::json::array();
  double base_alone = 0;
  table << "\nParallel evaluator alone (" << population
        << " evaluations of ~100 us, median of repeats):\n"
        << "  threads   evals/s    speedup  efficiency\n";
  for (const int t : threads) {
    parallel_executor ex(t);
    std::vector<real_vector> genomes(static_cast<std::size_t>(population),
                                     real_vector{std::vector<double>(30, 0.5)});
    std::vector<double> seconds;
    for (int rep = 0; rep < (o.quick ? 2 : 3 * o.repetitions); ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      ex.for_each(genomes.size(), [&](std::size_t i) { cpu.evaluate(genomes[i], {}); });
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const double rate = population / median(seconds);
    if (base_alone == 0) base_alone = rate / t;
    const double speedup = rate / (base_alone * threads.front());
    evaluator.push_back({{"threads", t},
                         {"evaluations_per_s", rate},
                         {"speedup", speedup},
                         {"efficiency", speedup / t * threads.front()}});
    table << "  " << std::setw(7) << t << std::setw(11) << std::setprecision(0) << rate
          << std::setw(10) << std::setprecision(2) << speedup << std::setw(11)
          << speedup / t * threads.front() << "\n";
  }
  out["evaluator_scaling"] = evaluator;
  return out;
}

[[maybe_unused]] const bool framework_bench_suite_registered = [] {
  add_bench_suite({"framework", "engine overhead per generation and evaluation thread scaling",
                   run_framework_suite});
  return true;
}();

}  // namespace
}  // namespace gnp

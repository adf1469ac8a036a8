// `gnp bench --suite evolution`: generation throughput of the GNP-RL pursuit experiment
// (configs/gnp-rl-pursuit.json: population 300, E episodes of S steps), evaluations and control
// steps per second, seconds per stage, and the scaling of the generation with threads. It runs
// the real engine in a temporary run directory and reads the stage times from timing.csv.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>

#include "core/bench_suite.hpp"
#include "core/experiment.hpp"
#include "core/json_io.hpp"

namespace gnp::soccer {
namespace {

// The experiment of configs/gnp-rl-pursuit.json, used when that file is not found from the
// working directory.
constexpr const char* k_fallback_config = R"({
  "seed": 1, "population_size": 300,
  "genome": {"id": "gnp", "params": {"nodes_per_function": 3, "sub_nodes": 2, "learning": true,
             "learner": {"alpha": 0.1, "gamma": 0.9, "policy": {"kind": "epsilon_greedy",
             "schedule": {"kind": "constant", "start": 0.1}}}}},
  "problem": {"id": "soccer", "params": {"scenario": "random", "episodes": 4,
              "episode": {"steps": 900}, "fitness": "ball-pursuit", "reward": "pursuit-progress"}},
  "pipeline": [{"id": "evaluate"}, {"id": "log"}, {"id": "checkpoint"},
    {"id": "select", "params": {"tournament_size": 6}},
    {"id": "vary", "params": {"elites": 1, "crossover_offspring": 120, "mutation_offspring": 179,
      "mutate_crossover_offspring": false,
      "crossover": {"id": "gnp-crossover", "params": {"probability": 0.1}},
      "mutation": {"id": "gnp-mutation", "params": {"connection_rate": 0.02,
                   "function_rate": 0.02, "param_rate": 0.02}}}}],
  "stop": {"generations": 50}, "checkpoint": {"keep_last": 3, "keep_every": 10}})";

nlohmann::json bench_config(int generations) {
  nlohmann::json c;
  const std::filesystem::path shipped = "configs/gnp-rl-pursuit.json";
  c = std::filesystem::exists(shipped) ? read_json_file(shipped)
                                       : nlohmann::json::parse(k_fallback_config);
  c["stop"] = {{"generations", generations}};
  c["checkpoint"] = {{"keep_last", 1}, {"keep_every", 0}};
  return c;
}

std::vector<std::map<std::string, double>> timed_run(const nlohmann::json& raw, int threads) {
  auto rows = run_timed_experiment(raw, threads, "evolution");
  // The first generation has no variation stages and warms caches up; the last stops after
  // its checkpoint.
  if (rows.size() > 2) {
    rows.erase(rows.begin());
    rows.pop_back();
  }
  return rows;
}

nlohmann::json run_suite(const bench_options& o, std::ostream& table) {
  const int generations = o.quick ? 3 : 8;
  const nlohmann::json raw = bench_config(generations);
  const nlohmann::json resolved = resolve_config(raw);
  const auto population = resolved.at("population_size").get<double>();
  const auto& pp = resolved.at("problem").at("params");
  const double steps_per_eval =
      pp.at("episodes").get<double>() * pp.at("episode").at("steps").get<double>();
  std::vector<int> threads = o.threads;
  if (threads.empty())
    for (int t = 1; t <= static_cast<int>(std::max(1U, std::thread::hardware_concurrency())); ++t)
      threads.push_back(t);

  nlohmann::json out;
  out["config"] = {{"population_size", population},
                   {"episodes", pp.at("episodes")},
                   {"steps_per_episode", pp.at("episode").at("steps")},
                   {"generations_measured", std::max(1, generations - 2)}};
  nlohmann::json rows = nlohmann::json::array();
  table << "GNP-RL pursuit generation (population " << population << ", " << steps_per_eval
        << " control steps per evaluation), median over generations:\n"
        << "  threads  evals/s  steps/s(M)  generation_s  evaluate_s  checkpoint_s  other_s  "
           "speedup  efficiency\n";
  double base_rate = 0;
  for (const int t : threads) {
    std::map<std::string, std::vector<double>> per_stage;
    for (int rep = 0; rep < (o.quick ? 1 : std::max(1, o.repetitions / 2)); ++rep)
      for (const auto& row : timed_run(raw, t))
        for (const auto& [k, v] : row)
          if (k != "generation") per_stage[k].push_back(v);
    nlohmann::json stages;
    for (const auto& [k, v] : per_stage)
      stages[k] = median(v);
    // Every generation re-evaluates the whole population (fitness depends on the generation).
    const double eval_s = stages.at("evaluate_s").get<double>();
    const double total_s = stages.at("total_s").get<double>();
    const double rate = population / eval_s;
    if (base_rate == 0) base_rate = rate / t * threads.front();
    const double speedup = rate / base_rate;
    const double checkpoint_s = stages.value("checkpoint_s", 0.0);
    rows.push_back({{"threads", t},
                    {"evaluations_per_s", rate},
                    {"control_steps_per_s", rate * steps_per_eval},
                    {"generation_s", total_s},
                    {"stage_seconds", stages},
                    {"speedup", speedup},
                    {"efficiency", speedup / t}});
    table << std::fixed << "  " << std::setw(7) << t << std::setw(9) << std::setprecision(0) << rate
          << std::setw(12) << std::setprecision(2) << rate * steps_per_eval / 1e6 << std::setw(14)
          << std::setprecision(3) << total_s << std::setw(12) << eval_s << std::setw(14)
          << checkpoint_s << std::setw(9) << total_s - eval_s - checkpoint_s << std::setw(9)
          << std::setprecision(2) << speedup << std::setw(12) << speedup / t << "\n";
  }
  out["scaling"] = rows;
  return out;
}

[[maybe_unused]] const bool evolution_bench_suite_registered = [] {
  add_bench_suite({"evolution",
                   "GNP-RL pursuit: evaluations/s, control steps/s, time per stage, thread "
                   "scaling",
                   run_suite});
  return true;
}();

}  // namespace
}  // namespace gnp::soccer

#pragma once
// Evaluating what a run produced, outside evolution: rebuild a run's soccer experiment from its
// directory, and test the top K individuals of its newest checkpoint on a scenario (for
// `gnp eval RUN --top K --scenario test-set` and `gnp show`).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/individual.hpp"
#include "core/population.hpp"
#include "evo/gnp_space.hpp"
#include "fitness/soccer_problem.hpp"

namespace gnp::fitness {

/// A run's genome space and soccer problem, rebuilt from its resolved config.
struct soccer_experiment {
  nlohmann::json config;  ///< resolved
  std::unique_ptr<evo::gnp_space> space;
  std::unique_ptr<problem<evo::gnp_genome>> owner;
  const soccer_problem* soccer = nullptr;
};

/// From a config (resolved or not); `where` (a file) prefixes errors. Throws input_error when the
/// config is not a `gnp` experiment on the `soccer` problem.
soccer_experiment load_soccer_experiment(const nlohmann::json& config, const std::string& where);
/// From RUN/config.json, with RUN/models as the cache of trained node models.
soccer_experiment load_run_experiment(const std::filesystem::path& run_dir);

/// The population of a run's newest valid checkpoint (older ones are tried when it is unreadable).
struct run_population {
  std::filesystem::path checkpoint;
  std::uint64_t generation = 0;
  population<evo::gnp_genome> pop;
  std::vector<std::size_t> order;  ///< slots, fittest first
};
run_population load_newest_population(const soccer_experiment& x,
                                      const std::filesystem::path& run_dir);

struct top_k_options {
  std::size_t k = 5;
  nlohmann::json scenario = "test-set";  ///< id or {id, params}
  /// null: the scenario's distinct starts (test-set: its size), else the problem's episodes.
  std::optional<std::size_t> episodes;
  /// Testing mode by default: learning off and greedy sub-node choice (epsilon 0). With `online`
  /// the individuals keep learning with the run's settings during the test.
  bool online = false;
  int threads = 0;  ///< 0: all cores
};

struct top_k_row {
  std::size_t rank = 0;  ///< 1 = fittest in the checkpoint
  std::uint64_t id = 0;
  double training_fitness = 0.0;  ///< as recorded in the checkpoint
  soccer_run test;
};

struct top_k_result {
  std::filesystem::path checkpoint;
  std::uint64_t generation = 0;
  nlohmann::json scenario;  ///< resolved
  std::size_t episodes = 0;
  std::vector<std::string> objective_names;
  std::vector<top_k_row> rows;

  /// {checkpoint, generation, scenario, episodes, objective_names,
  ///  rows: [{rank, id, training_fitness, test_fitness, objectives: {name: value},
  ///          metrics: sim::summarize(episodes)}]}
  nlohmann::json to_json() const;
};

/// Evaluates the `k` fittest individuals of the newest valid checkpoint of `run_dir` (in
/// parallel, deterministic at any thread count). Episodes use the run's seed and the
/// checkpoint's generation, so every individual meets the same starts and respawns. Throws
/// input_error for a directory that is not a soccer GNP run or has no valid checkpoint.
top_k_result evaluate_top_k(const std::filesystem::path& run_dir, const top_k_options& options);

}  // namespace gnp::fitness

#pragma once
// `gnp eval RUN --top K`: the K fittest individuals of a run's newest checkpoint on one test
// scenario, through the test battery (test_battery.hpp) with the run's seed as the test seed:
// the fittest individual's row is exactly what the after-run test (`soccer-test`) and
// `gnp compare` measure for it on that scenario, whatever generation the run stopped at.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "soccer/scored_episodes.hpp"

namespace gnp::soccer {

struct top_k_options {
  std::size_t k = 5;
  nlohmann::json scenario = "test-set";  ///< id or {id, params}
  /// null: the battery's rule (a fixed scenario's distinct starts, else the problem's episodes).
  std::optional<std::size_t> episodes;
  /// null: the run's seed.
  std::optional<std::uint64_t> seed;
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
  std::uint64_t seed = 0;   ///< the test seed
  nlohmann::json scenario;  ///< resolved
  std::size_t episodes = 0;
  std::vector<std::string> objective_names;
  std::vector<top_k_row> rows;

  /// {checkpoint, generation, seed, scenario, episodes, objective_names,
  ///  rows: [{rank, id, training_fitness, test_fitness, objectives: {name: value},
  ///          metrics: sim::summarize(episodes)}]}
  nlohmann::json to_json() const;
};

/// Tests the `k` fittest individuals of the newest valid checkpoint of `run_dir` (in parallel,
/// deterministic at any thread count). Throws input_error for a directory that is not a soccer
/// GNP run or has no valid checkpoint.
top_k_result evaluate_top_k(const std::filesystem::path& run_dir, const top_k_options& options);

}  // namespace gnp::soccer

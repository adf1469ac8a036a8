#pragma once
// The test of a finished soccer run (after-run step `soccer-test`): the fittest individual of the
// newest checkpoint and any number of reference controllers on the test battery
// (test_battery.hpp) with the run's seed as the test seed, scored by the run's own fitness
// function in testing mode. The reference rows depend on the run's seed and problem only, not
// on how long the run lasted; the `best` row is what `gnp eval RUN --top 1` and `gnp compare`
// measure for the same individual.
//
//   "after_run": [{"id": "soccer-test", "params": {
//       "scenarios": ["test-set", "close-to-wall-1", ...],     default: these five
//       "episodes": null,            null: a fixed scenario's distinct starts, else the problem's
//       "references": [{"name": "fuzzy-rl", "controller": {...}}, ...]}}]
//
// Writes RUN/final_test.json and RUN/final_test.csv and prints the table: per controller and
// scenario, and over all scenarios together ("all": episodes pooled), the test fitness, balls
// reached, mean |angle to ball|, wall contacts, close-to-wall steps (per episode) and mean speed.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "soccer/soccer_problem.hpp"

namespace gnp::soccer {

struct test_reference {
  std::string name;
  nlohmann::json controller;  ///< resolved controller reference
};

struct soccer_test_options {
  std::vector<nlohmann::json> scenarios;  ///< resolved scenario references
  std::optional<std::size_t> episodes;
  std::vector<test_reference> references;
  int threads = 0;

  /// From the step's resolved parameters.
  static soccer_test_options from_params(const nlohmann::json& params);
};

struct test_cell {
  std::string controller;  ///< "best" or a reference's name
  std::string scenario;    ///< scenario id, or "all"
  std::size_t episodes = 0;
  double fitness = 0.0;    ///< mean episode score
  nlohmann::json metrics;  ///< sim::summarize of the episodes
};

struct soccer_test_report {
  std::uint64_t seed = 0;        ///< the test seed (the run's)
  std::uint64_t generation = 0;  ///< of the checkpoint the best came from (not used by the test)
  std::uint64_t best_id = 0;
  double best_training_fitness = 0.0;
  std::vector<test_cell> cells;  ///< controller-major, scenarios in order, then "all"

  nlohmann::json to_json() const;
  std::string to_csv() const;
  /// The table for a terminal.
  std::string to_table() const;
};

/// Tests `run_dir` (deterministic at any thread count).
soccer_test_report run_soccer_test(const std::filesystem::path& run_dir,
                                   const soccer_test_options& options);

}  // namespace gnp::soccer

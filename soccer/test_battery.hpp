#pragma once
// The test battery: how `gnp eval RUN`, the after-run step `soccer-test` and `gnp compare` test
// a controller, so that their numbers can be set side by side.
//
// For a test seed s (a run's seed; in `gnp compare`, the method-seed's seed), episode e of every
// test scenario runs with the episode seed `battery_episode_seed(s)` and index e: every
// controller, every run and every generation tested with the same seed meets the same starts
// and the same respawns. Nothing of the run (its generation, the individual's rank or slot)
// enters the test.
//
// Episodes per scenario (`test_episodes`): the number asked for, else the scenario's distinct
// starts (a fixed scenario such as `test-set`: its 20 starts), else the scoring problem's
// `episodes` (seeded scenarios such as `close-to-wall-k`).
//
// The scoring problem gives the world, the episode options, the fitness function and the
// reward; each scenario's result is `soccer_problem::run_episodes`, and the pooled scope "all"
// (`pooled_scope`) holds every episode of every scenario.
//
// A GNP individual is tested as the program `test_program` builds: learning off and greedy
// sub-node choice (or, online, the run's GNP-RL settings), its random draws (fuzzy judgments,
// epsilon-greedy) keyed by the battery and the episode, never by the individual's position.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evo/gnp_program.hpp"
#include "sim/trace.hpp"
#include "soccer/soccer_problem.hpp"

namespace gnp::soccer {

/// The episode seed every test with test seed `seed` runs with.
std::uint64_t battery_episode_seed(std::uint64_t seed) noexcept;

/// Episodes of a test on `scenario`: `requested`, else its distinct starts, else
/// `problem_episodes`.
std::size_t test_episodes(const sim::scenario& scenario, std::optional<std::size_t> requested,
                          std::size_t problem_episodes);

/// The program a GNP individual is tested as: learning off and epsilon 0, or with `online` the
/// settings `rl` (the run's); throws input_error when the genome does not fit the space.
std::unique_ptr<evo::gnp_program> test_program(const evo::gnp_space& space,
                                               const evo::gnp_genome& genome,
                                               const evo::rl_options& rl, bool online);

/// One scope of a test: a scenario, or "all".
struct test_scope {
  std::string scenario;
  std::size_t episodes = 0;
  double fitness = 0.0;    ///< mean episode score
  nlohmann::json metrics;  ///< sim::summarize of the episodes

  /// {scenario, episodes, fitness, metrics}
  nlohmann::json to_json() const;
};

/// The scope `name` pooling every episode of `runs`: fitness the mean of all their episode
/// scores, metrics summarised over all their episodes.
test_scope pooled_scope(const std::vector<const soccer_run*>& runs, const std::string& name);

class test_battery {
 public:
  /// `scenarios`: scenario references (ids or {id, params}); `episodes`: per scenario (null:
  /// the rule of `test_episodes`). `where` names the scenarios in errors (input_error).
  test_battery(const soccer_problem& scoring, const std::vector<nlohmann::json>& scenarios,
               std::optional<std::size_t> episodes, const std::string& where);

  std::size_t size() const noexcept { return m_scenarios.size(); }
  const std::string& scenario_id(std::size_t s) const { return m_ids.at(s); }
  /// The resolved reference of scenario s.
  const nlohmann::json& scenario_ref(std::size_t s) const { return m_refs.at(s); }
  std::size_t episodes(std::size_t s) const { return m_episodes.at(s); }
  const soccer_problem& scoring() const noexcept { return m_scoring; }
  const sim::scenario& scenario(std::size_t s) const { return *m_scenarios.at(s); }

  /// result[c][s]: controller c on scenario s, each (c, s) on its own clone of the controller,
  /// in parallel (threads <= 0: all cores); the same bytes at any thread count.
  std::vector<std::vector<soccer_run>> run(const std::vector<const sim::controller*>& controllers,
                                           std::uint64_t seed, int threads) const;

  /// The scopes of one controller's runs (one per scenario, in order), then "all".
  std::vector<test_scope> scopes(const std::vector<soccer_run>& runs) const;

  /// The first episode of scenario s traced into `trace`: the start, respawns and controller
  /// state of episode 0 in `run`.
  void trace_first_episode(std::size_t s, const sim::controller& controller, std::uint64_t seed,
                           sim::trace_writer& trace) const;

 private:
  const soccer_problem& m_scoring;
  std::vector<nlohmann::json> m_refs;
  std::vector<std::string> m_ids;
  std::vector<sim::scenario_ptr> m_scenarios;
  std::vector<std::size_t> m_episodes;
};

}  // namespace gnp::soccer

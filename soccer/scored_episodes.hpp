#pragma once
// Running any controller on a scenario, every episode scored by a fitness function as it runs:
// the episode loop the soccer problem evaluates individuals with and the test battery tests
// every controller with.
//
//   const soccer::soccer_run r = soccer::run_scored_episodes(
//       {world, episode_options, scenario, fitness, reward}, controller, episode_seed, 20);
//
// Episode e (0-based) runs with `episode_seed` and index e (sim::episode_runner), so two
// controllers given the same seed meet the same starts and respawns. The fitness function (and
// is cloned once per call and restarted (`begin`) before every episode; the reward, if any, keeps
// no state (control/reward.hpp), so one instance serves every call; the controller keeps its
// state across the episodes (the runner resets it at each start).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/problem.hpp"
#include "fitness/fitness_function.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace gnp::soccer {

/// What one batch of episodes did, for reports and introspection.
struct soccer_run {
  /// fitness: the mean episode score; objectives: each the mean over the episodes where it is
  /// defined (NaN where none is).
  evaluation result;
  std::vector<sim::episode_metrics> episodes;
  std::vector<fitness::episode_score> scores;
  std::vector<std::uint64_t> node_visits;  ///< GNP programs: per node, summed over the episodes
  std::vector<std::uint64_t> sub_visits;   ///< GNP programs: per sub-node (node-major order)
  std::uint64_t guard_trips = 0;
};

/// Where and how the episodes run and are scored (every reference must outlive the call).
struct episode_setting {
  const sim::world_def& world;
  const sim::episode_options& episode;
  const sim::scenario& scenario;
  const fitness::fitness_function& fitness;
  sim::reward_function* reward = nullptr;  ///< per-step reward of learning controllers
};

/// `count` episodes of `controller`; throws std::runtime_error when the fitness function returns
/// a non-finite score.
soccer_run run_scored_episodes(const episode_setting& setting, sim::controller& controller,
                               std::uint64_t episode_seed, std::size_t count);

}  // namespace gnp::soccer

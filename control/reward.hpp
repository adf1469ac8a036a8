#pragma once
// Per-step reward functions for every learner, registered by id with their parameters:
//
//   auto r = gnp::control::reward_registry().create("pursuit", "reward");
//   runner.run(scenario, controller, seed, episode, {.reward = r.get()});
//
// A reward sees the observation before a step, the command and the observation after it (with
// the step's events) and returns a number; it must be deterministic and keep no state between
// steps, so one instance may serve a whole training run. Shipped (formulas in
// docs/controllers.md, parameters in `gnp list`):
//
//   pursuit          rewards/pursuit.hpp          facing the ball, a bonus on every reach
//   wall-avoidance   rewards/wall_avoidance.hpp   moving forwards, penalties near and on walls
//   pursuit-avoid    rewards/pursuit_avoid.hpp    pursuit plus the wall penalties, weighted
//   pursuit-progress rewards/pursuit_progress.hpp progress towards the ball (GNP-RL's default)
//
// One registry serves every learner: the learning controllers' training, the `controller` node's
// on-line learning and GNP-RL's Sarsa (the soccer problem's `reward`).

#include <memory>

#include "core/registry.hpp"
#include "sim/episode.hpp"

namespace gnp::control {

using reward_ptr = std::unique_ptr<sim::reward_function>;

/// Every reward function, by id. Factories receive their resolved parameters.
inline gnp::registry<reward_ptr>& reward_registry() {
  static gnp::registry<reward_ptr> r("reward");
  return r;
}

}  // namespace gnp::control

#pragma once
// The small episodic environments of Sutton and Barto's chapter 6 (random walk, windy
// gridworld, cliff walking), so the book's examples can be reproduced, and helpers that run a
// tabular learner on any of them.
//
// An environment is a value type with
//   std::size_t states() const;  std::size_t actions() const;  std::size_t start() const;
//   step_result step(std::size_t state, std::size_t action, rng&) const;
// States and actions are indices. The environments hold no episode state, so one instance can
// be shared by threads.

#include <cstddef>

#include "core/rng.hpp"
#include "rl/policy.hpp"

namespace gnp::rl {

struct step_result {
  std::size_t state;  ///< the next state S' (meaningless when terminal)
  double reward;      ///< R
  bool terminal;      ///< S' is terminal
};

struct episode_stats {
  std::size_t steps = 0;  ///< transitions taken
  double return_ = 0;     ///< undiscounted sum of rewards
  bool reached_terminal = false;
};

/// One episode of on-policy control with the five-argument protocol of tabular_learner.hpp
/// (select, step, select, update). Stops at a terminal state or after `max_steps` transitions;
/// calls learner.end_episode() either way.
template <class Env, class Learner>
episode_stats run_episode(const Env& env, Learner& learner, rng& r, std::size_t max_steps) {
  episode_stats stats;
  std::size_t s = env.start();
  std::size_t a = learner.select_action(s, r);
  while (stats.steps < max_steps) {
    const step_result out = env.step(s, a, r);
    ++stats.steps;
    stats.return_ += out.reward;
    if (out.terminal) {
      learner.update_terminal(s, a, out.reward);
      stats.reached_terminal = true;
      break;
    }
    const std::size_t a2 = learner.select_action(out.state, r);
    learner.update(s, a, out.reward, out.state, a2);
    s = out.state;
    a = a2;
  }
  learner.end_episode();
  return stats;
}

/// Follows the greedy policy of `q` (anything with `row(s)`) from the start, ties broken by `r`,
/// without learning; stops at a terminal state or after `max_steps`.
template <class Env, class Table>
episode_stats greedy_episode(const Env& env, const Table& q, rng& r, std::size_t max_steps) {
  episode_stats stats;
  std::size_t s = env.start();
  while (stats.steps < max_steps) {
    const step_result out = env.step(s, greedy_action(q.row(s), r), r);
    ++stats.steps;
    stats.return_ += out.reward;
    if (out.terminal) {
      stats.reached_terminal = true;
      break;
    }
    s = out.state;
  }
  return stats;
}

}  // namespace gnp::rl

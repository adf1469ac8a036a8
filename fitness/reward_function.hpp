#pragma once
// Per-step reward functions for online learners (GNP-RL's Sarsa), registered by id with a
// schema. A reward function is a sim::reward_function (the episode runner calls `reward(before,
// cmd, after)` after each step of a learning controller) with a `begin` before every episode
// and a `clone` per evaluation.

#include <memory>

#include "core/registry.hpp"
#include "sim/episode.hpp"

namespace gnp::fitness {

class step_reward : public sim::reward_function {
 public:
  virtual void begin() {}
  virtual std::unique_ptr<step_reward> clone() const = 0;
};

using step_reward_ptr = std::unique_ptr<step_reward>;

inline gnp::registry<step_reward_ptr>& reward_registry() {
  static gnp::registry<step_reward_ptr> r("reward function");
  return r;
}

}  // namespace gnp::fitness

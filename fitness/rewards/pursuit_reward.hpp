#pragma once
// `pursuit_reward`: the per-step reward of GNP-RL ball pursuit.
//
//   r = reach_reward                                  if the step reached the ball
//     + angle_weight    * (|angle before| - |angle after|) / 180
//     + distance_weight * (distance before - distance after)   (m)
//     - wall_penalty                                  if the step touched a wall
// The shaping terms (angle and distance progress) are skipped on a step that respawned the
// ball, whose jump in angle and distance the robot did not cause.

#include "fitness/reward_function.hpp"

namespace gnp::fitness {

struct pursuit_reward_weights {
  double reach = 1.0;
  double angle = 1.0;
  double distance = 5.0;
  double wall = 0.0;
};

class pursuit_reward final : public step_reward {
 public:
  explicit pursuit_reward(pursuit_reward_weights w) : m_w(w) {}
  double reward(const sim::observation& before, const sim::command& cmd,
                const sim::observation& after) override;
  step_reward_ptr clone() const override { return std::make_unique<pursuit_reward>(*this); }

 private:
  pursuit_reward_weights m_w;
};

}  // namespace gnp::fitness

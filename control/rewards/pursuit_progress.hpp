#pragma once
// `pursuit-progress`: GNP-RL's per-step reward for ball pursuit (the soccer problem's default
// `reward`).
//
//   r = reach_reward                                  if the step reached the ball
//     + angle_weight    * (|angle before| - |angle after|) / 180
//     + distance_weight * (distance before - distance after)   (m)
//     - wall_penalty                                  if the step touched a wall
//
// The shaping terms (angle and distance progress) are skipped on a step that respawned the
// ball, whose jump in angle and distance the robot did not cause. Unlike `pursuit`
// (rewards/pursuit.hpp), which pays for facing the ball at every step, this pays for progress
// only, so a sub-node that keeps the robot where it is earns nothing.

#include <cmath>

#include "sim/episode.hpp"

namespace gnp::control {

struct pursuit_progress_weights {
  double reach = 1.0;
  double angle = 1.0;
  double distance = 5.0;
  double wall = 0.0;
};

class pursuit_progress_reward final : public sim::reward_function {
 public:
  explicit pursuit_progress_reward(pursuit_progress_weights w) : m_w(w) {}
  double reward(const sim::observation& before, const sim::command&,
                const sim::observation& after) override {
    double r = 0.0;
    if (after.events.ball_reached) r += m_w.reach;
    if (after.events.wall_contact) r -= m_w.wall;
    if (!after.events.ball_respawned) {
      r += m_w.angle * (std::abs(before.ball_angle_deg) - std::abs(after.ball_angle_deg)) / 180.0;
      r += m_w.distance * (before.ball_distance_m - after.ball_distance_m);
    }
    return r;
  }

 private:
  pursuit_progress_weights m_w;
};

}  // namespace gnp::control

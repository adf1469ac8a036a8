#pragma once
// `pursuit-avoid`: ball pursuit with wall avoidance, for the multi-behaviour Fuzzy-RL (method 4).
//
//   r = pursuit_weight * r_pursuit + avoid_weight * p_wall
//
// with r_pursuit the `pursuit` reward (rewards/pursuit.hpp) and p_wall the penalties of
// `wall-avoidance` (rewards/wall_avoidance.hpp, without its forward term):
//   p_wall = -proximity_weight * max(0, 1 - clearance_after / safe_m) - contact_penalty * contact.
// Parameters (defaults): pursuit_weight 1, avoid_weight 1, angle_scale_deg 90, progress_weight
// 0, reach_bonus 3, proximity_weight 1, safe_m 0.10, contact_penalty 1. The larger bonus and
// the shorter safe distance than the single-behaviour rewards' keep balls at the wall worth
// reaching.

#include "control/rewards/pursuit.hpp"
#include "control/rewards/wall_avoidance.hpp"

namespace gnp::control {

class pursuit_avoid_reward final : public sim::reward_function {
 public:
  pursuit_avoid_reward(double pursuit_weight, double avoid_weight, pursuit_reward pursuit,
                       wall_avoidance_reward wall)
      : m_pursuit_weight(pursuit_weight),
        m_avoid_weight(avoid_weight),
        m_pursuit(pursuit),
        m_wall(wall) {}

  double reward(const sim::observation& before, const sim::command&,
                const sim::observation& after) override {
    return m_pursuit_weight * m_pursuit.value(before, after) +
           m_avoid_weight * m_wall.penalty(after);
  }

 private:
  double m_pursuit_weight;
  double m_avoid_weight;
  pursuit_reward m_pursuit;
  wall_avoidance_reward m_wall;
};

}  // namespace gnp::control

#pragma once
// `wall-avoidance`: reward for moving without approaching or touching walls.
//
//   r = forward_weight * max(0, speed_after) / (1 m/s)
//       - proximity_weight * max(0, 1 - clearance_after / safe_m)
//       - contact_penalty * [the step touched a wall]
//
// where clearance is the gap between the robot body and the nearest wall (m) and speed the
// forward speed (m/s). The forward term keeps a learner from standing still in the middle of the
// field. Parameters (defaults): forward_weight 0.2, proximity_weight 1, safe_m 0.15 (> 0),
// contact_penalty 1.

#include "sim/episode.hpp"

namespace gnp::control {

class wall_avoidance_reward final : public sim::reward_function {
 public:
  wall_avoidance_reward(double forward_weight, double proximity_weight, double safe_m,
                        double contact_penalty)
      : m_forward_weight(forward_weight),
        m_proximity_weight(proximity_weight),
        m_inv_safe_m(1.0 / safe_m),
        m_contact_penalty(contact_penalty) {}

  /// The penalties alone (proximity and contact, <= 0), for the combined rewards.
  double penalty(const sim::observation& after) const noexcept {
    const double near = 1.0 - after.wall_clearance_m * m_inv_safe_m;
    return -m_proximity_weight * (near > 0.0 ? near : 0.0) -
           (after.events.wall_contact ? m_contact_penalty : 0.0);
  }
  double reward(const sim::observation&, const sim::command&,
                const sim::observation& after) override {
    const double v = after.speed_mps > 0.0 ? after.speed_mps : 0.0;
    return m_forward_weight * v + penalty(after);
  }

 private:
  double m_forward_weight;
  double m_proximity_weight;
  double m_inv_safe_m;
  double m_contact_penalty;
};

}  // namespace gnp::control

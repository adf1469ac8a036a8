#pragma once
// `pursuit`: reward for facing the ball, closing in on it and reaching it.
//
//   r = reach_bonus                                          when the step reached the ball
//   r = 1 - |ball_angle_after| / angle_scale_deg
//       + progress_weight * (ball_distance_before - ball_distance_after) / dt     otherwise
//
// so facing the ball earns 1, a ball at angle_scale_deg earns 0 and one behind -1 (with the
// default scale of 90 degrees), and closing in at v m/s adds progress_weight * v (dt is the
// control step, from the observations' times). The angle and distance after a reach are the new
// ball's, hence the bonus replaces them. Parameters: angle_scale_deg (default 90, > 0),
// progress_weight (default 0: controllers with a fixed speed need no progress term),
// reach_bonus (default 1).

#include "sim/episode.hpp"

namespace gnp::control {

class pursuit_reward final : public sim::reward_function {
 public:
  pursuit_reward(double angle_scale_deg, double progress_weight, double reach_bonus)
      : m_inv_scale(1.0 / angle_scale_deg),
        m_progress_weight(progress_weight),
        m_reach_bonus(reach_bonus) {}

  /// The pursuit reward of a step, for the combined rewards too.
  double value(const sim::observation& before, const sim::observation& after) const noexcept {
    if (after.events.ball_reached) return m_reach_bonus;
    const double a = after.ball_angle_deg < 0.0 ? -after.ball_angle_deg : after.ball_angle_deg;
    double r = 1.0 - a * m_inv_scale;
    const double dt = after.time_s - before.time_s;
    if (m_progress_weight != 0.0 && dt > 0.0)
      r += m_progress_weight * (before.ball_distance_m - after.ball_distance_m) / dt;
    return r;
  }
  double reward(const sim::observation& before, const sim::command&,
                const sim::observation& after) override {
    return value(before, after);
  }

 private:
  double m_inv_scale;
  double m_progress_weight;
  double m_reach_bonus;
};

}  // namespace gnp::control

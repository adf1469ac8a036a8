#pragma once
// `pursue`: proportional steering towards the ball, a reference for pursuit controllers.
//
// Each step it steers by `gain` times the ball angle (the heading change asked for the step, at
// most `max_steer_deg`), at a forward speed `speed_mps` * max(0, 1 - |ball angle| /
// `slow_angle_deg`): full speed when the ball is ahead, turning in place when it is far to the
// side or behind. No trigonometry, no state.

#include "sim/controller.hpp"

namespace gnp::sim {

class pursue_controller final : public controller {
 public:
  pursue_controller(double speed_mps, double gain, double max_steer_deg, double slow_angle_deg)
      : m_speed_mps(speed_mps),
        m_gain(gain),
        m_max_steer_deg(max_steer_deg),
        m_inv_slow_angle(1.0 / slow_angle_deg) {}

  void reset(const episode_context&) override {}
  command act(const observation& obs) override {
    const double a = obs.ball_angle_deg;
    double steer = m_gain * a;
    steer = steer > m_max_steer_deg ? m_max_steer_deg
                                    : (steer < -m_max_steer_deg ? -m_max_steer_deg : steer);
    const double slow = 1.0 - (a < 0.0 ? -a : a) * m_inv_slow_angle;
    return command::steer(slow > 0.0 ? m_speed_mps * slow : 0.0, steer);
  }
  controller_ptr clone() const override { return std::make_unique<pursue_controller>(*this); }

 private:
  double m_speed_mps;
  double m_gain;
  double m_max_steer_deg;
  double m_inv_slow_angle;
};

}  // namespace gnp::sim

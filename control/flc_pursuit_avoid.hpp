#pragma once
// `flc-pursuit-avoid`: ball pursuit with wall avoidance from three fuzzy systems (method 1).
//
// A pursuit system and an avoidance system (each with `steering` and `speed` outputs, as in
// flc_controller.hpp) propose commands; an arbitration system infers the weights ws and wv in
// [0, 1] of the avoidance proposal (outputs `steer_weight` and `speed_weight`) from the nearest
// wall's distance and angle and the ball's distance, and the command is the blend
//
//   steering = (1 - ws) steering_pursuit + ws steering_avoid      (degrees per step)
//   speed    = (1 - wv) speed_pursuit    + wv speed_avoid         (m/s)
//
// Separate weights let the avoidance slow the robot down (or back it off) in front of a wall
// while the pursuit keeps turning it towards the ball, and steer it away from a wall it runs
// along; with the ball near, both weights fall to 0 so balls at the wall are still reached.
//
// Parameters (files as in shipped_systems.hpp):
//   pursuit  configs/fuzzy/flc-pursuit.fll
//   avoid    configs/fuzzy/flc-avoid.fll
//   arbiter  configs/fuzzy/flc-arbiter.fll

#include <cstddef>
#include <string>

#include "control/bound_system.hpp"
#include "sim/controller.hpp"

namespace gnp::control {

class flc_pursuit_avoid final : public sim::controller {
 public:
  /// Throws `gnp::input_error` naming the file for a missing output or an unbound input.
  flc_pursuit_avoid(const fuzzy::system& pursuit, const std::string& pursuit_where,
                    const fuzzy::system& avoid, const std::string& avoid_where,
                    const fuzzy::system& arbiter, const std::string& arbiter_where);

  void reset(const sim::episode_context&) override {}
  sim::command act(const sim::observation& obs) override {
    const double* w = m_arbiter.evaluate(obs);
    const double ws = unit(w[m_steer_weight]);
    const double wv = unit(w[m_speed_weight]);
    const double* p = m_pursuit.evaluate(obs);
    double steer = finite_or_zero(p[m_pursuit_steer]);
    double speed = finite_or_zero(p[m_pursuit_speed]);
    if (ws > 0.0 || wv > 0.0) {
      const double* a = m_avoid.evaluate(obs);
      steer = (1.0 - ws) * steer + ws * finite_or_zero(a[m_avoid_steer]);
      speed = (1.0 - wv) * speed + wv * finite_or_zero(a[m_avoid_speed]);
    }
    return sim::command::steer(speed, steer);
  }
  sim::controller_ptr clone() const override { return std::make_unique<flc_pursuit_avoid>(*this); }

 private:
  static double finite_or_zero(double x) noexcept { return x == x ? x : 0.0; }
  static double unit(double x) noexcept {
    return x == x ? (x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x)) : 0.0;
  }

  bound_system m_pursuit;
  bound_system m_avoid;
  bound_system m_arbiter;
  std::size_t m_pursuit_steer, m_pursuit_speed;
  std::size_t m_avoid_steer, m_avoid_speed;
  std::size_t m_steer_weight, m_speed_weight;
};

}  // namespace gnp::control

#pragma once
// Hand-calibrated fuzzy logic controllers (method 1): one Mamdani system, inputs bound to
// sensors by name, outputs `steering` (heading change per control step, degrees, CCW +) and
// `speed` (forward speed, m/s), sent as a steer-mode command. Nothing learns, nothing is random.
//
// Registered ids (sim::controller_registry()):
// - `flc-pursuit`: ball pursuit from the angle to the ball (7 terms NL .. PL) and the distance to
//   it; `system` defaults to configs/fuzzy/flc-pursuit.fll;
// - `flc-avoid`: wall avoidance from the angle to and the distance from the nearest wall;
//   `system` defaults to configs/fuzzy/flc-avoid.fll.
// Both take one parameter, `system`: the FLL (or JSON) file of the system; see
// shipped_systems.hpp for how shipped paths resolve. The FAM tables are in docs/controllers.md.

#include <cstddef>
#include <string>

#include "control/bound_system.hpp"
#include "sim/controller.hpp"

namespace gnp::control {

class flc_controller final : public sim::controller {
 public:
  /// Throws `gnp::input_error` at `where` when `s` lacks a `steering` or `speed` output or has an
  /// input that is not a sensor.
  flc_controller(const fuzzy::system& s, const std::string& where);

  void reset(const sim::episode_context&) override {}
  sim::command act(const sim::observation& obs) override {
    const double* out = m_system.evaluate(obs);
    const double steer = out[m_steer];
    const double speed = out[m_speed];
    // No rule fired (an input outside every term): stand still rather than send NaN.
    return sim::command::steer(speed == speed ? speed : 0.0, steer == steer ? steer : 0.0);
  }
  sim::controller_ptr clone() const override { return std::make_unique<flc_controller>(*this); }
  /// The strongest rule of the last `act` by firing degree (weight x condition, as the engine
  /// computes it), e.g. `rule 12 (0.83): if ball_angle is PS and ... then ...; 4 rules fire`;
  /// empty when no rule fires. Only meaningful after an `act`.
  std::string describe_last_action() const override;

  const bound_system& system() const noexcept { return m_system; }

 private:
  bound_system m_system;
  std::size_t m_steer;
  std::size_t m_speed;
};

}  // namespace gnp::control

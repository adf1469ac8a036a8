#pragma once
// `speed-control`: rewards holding a useful forward speed; penalises stopping, reversing and
// dithering (frequent sign changes of the forward speed or of the turn). Score in [0, 1]:
//
//   score = C * (1 - reverse_weight * F_rev) / (1 + dither_weight * D)
//
// over the N steps of the episode, with v_t = after.speed_mps and w_t = after.turn_rate_dps:
//   C     = (1/N) sum_t min(1, v_t / target_mps) over the steps with v_t > stop_mps (a stopped
//           or reversing step earns 0)
//   F_rev = (steps with v_t < -stop_mps) / N
//   D     = sign changes per second: changes of the sign of v_t (ignoring |v_t| <= stop_mps)
//           plus changes of the sign of w_t (ignoring |w_t| <= turn_deadband_dps), divided by
//           the episode's elapsed time (sum of after.time_s - before.time_s; D = 0 when it is 0).
// 0 for an episode with no steps. A robot standing still scores 0; one driving forwards at
// target_mps or faster along steady curves scores 1.
// Objectives: mean_speed_mps (mean of v_t), stopped_fraction (|v_t| <= stop_mps),
// reverse_fraction (F_rev), sign_changes_per_s (D); NaN without steps.

#include <cstdint>

#include "fitness/fitness_function.hpp"

namespace gnp::fitness {

struct speed_control_params {
  double target_mps = 0.5;          ///< forward speed that earns full credit, m/s, > 0
  double stop_mps = 0.05;           ///< |speed| at or under this counts as stopped, m/s
  double turn_deadband_dps = 30.0;  ///< |turn rate| at or under this has no sign, deg/s
  double reverse_weight = 1.0;      ///< in [0, 1]
  double dither_weight = 0.2;       ///< per sign change per second, >= 0
};

class speed_control final : public fitness_function {
 public:
  explicit speed_control(speed_control_params p) : m_p(p) {}

  std::vector<std::string> objective_names() const override {
    return {"mean_speed_mps", "stopped_fraction", "reverse_fraction", "sign_changes_per_s"};
  }
  void begin() override;
  void observe(const sim::observation& before, const sim::command& cmd,
               const sim::observation& after) noexcept override;
  episode_score finish() override;
  fitness_function_ptr clone() const override { return std::make_unique<speed_control>(*this); }

 private:
  speed_control_params m_p;
  std::uint64_t m_steps = 0;
  std::uint64_t m_stopped = 0;
  std::uint64_t m_reversing = 0;
  std::uint64_t m_sign_changes = 0;
  double m_credit_sum = 0.0;
  double m_speed_sum_mps = 0.0;
  double m_elapsed_s = 0.0;
  int m_speed_sign = 0;  ///< last sign outside the dead band, 0 before any
  int m_turn_sign = 0;
};

}  // namespace gnp::fitness

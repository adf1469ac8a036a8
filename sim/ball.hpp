#pragma once
// The ball: its state and its rolling.
//
// The ball rolls with a constant deceleration a = mu * g against its velocity, so from speed v it
// stops after v^2 / (2 a). Within a substep in which it would stop, it moves exactly that far and
// rests. Below `rest_speed_mps` it snaps to rest, so it never creeps forever.

#include <cmath>

namespace gnp::sim {

struct ball_state {
  double x_m = 0.0;  ///< centre, field frame
  double y_m = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;

  double speed_mps() const noexcept { return std::sqrt(vx_mps * vx_mps + vy_mps * vy_mps); }
};

/// Rolls the ball for `dt_s` with deceleration `decel_mps2` >= 0.
inline void roll_ball(ball_state& b, double decel_mps2, double rest_speed_mps,
                      double dt_s) noexcept {
  const double v2 = b.vx_mps * b.vx_mps + b.vy_mps * b.vy_mps;
  if (v2 == 0.0) return;
  const double v = std::sqrt(v2);
  const double dv = decel_mps2 * dt_s;
  if (v <= dv) {
    // Stops inside this substep, after v / a seconds and v^2 / (2 a) metres.
    const double travel = 0.5 * v / decel_mps2;  // = v^2 / (2 a) / v, per unit of velocity
    b.x_m += b.vx_mps * travel;
    b.y_m += b.vy_mps * travel;
    b.vx_mps = 0.0;
    b.vy_mps = 0.0;
    return;
  }
  // Constant deceleration along the direction of motion: mean speed over the substep is v - dv/2.
  const double inv_v = 1.0 / v;
  const double move = dt_s * (v - 0.5 * dv) * inv_v;
  b.x_m += b.vx_mps * move;
  b.y_m += b.vy_mps * move;
  const double scale = (v - dv) * inv_v;
  b.vx_mps *= scale;
  b.vy_mps *= scale;
  if (v - dv < rest_speed_mps) {
    b.vx_mps = 0.0;
    b.vy_mps = 0.0;
  }
}

}  // namespace gnp::sim

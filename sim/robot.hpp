#pragma once
// The differential-drive robot: its state and the exact integration of its motion.
//
// Unicycle model: forward speed v = (left + right) / 2 and turn rate w = (right - left) /
// wheel_separation (rad/s, counter-clockwise positive). Over a time dt with constant wheel
// speeds the centre moves along a circular arc (a straight line when w = 0). With h = w dt / 2
// the exact displacement is the chord
//     v dt * sin(h)/h * (cos(theta + h), sin(theta + h)),
// which has no division by w and is exact for every w, including 0 (see geometry.hpp).

#include <algorithm>
#include <cmath>

#include "sim/geometry.hpp"

namespace gnp::sim {

struct robot_state {
  double x_m = 0.0;  ///< centre, field frame
  double y_m = 0.0;
  double heading_rad = 0.0;  ///< in (-pi, pi], 0 along +x, counter-clockwise positive
  double heading_cos = 1.0;  ///< cos(heading_rad), kept in step with it
  double heading_sin = 0.0;  ///< sin(heading_rad)
  double left_mps = 0.0;     ///< current wheel speeds
  double right_mps = 0.0;

  /// A robot at rest at (x, y) with heading `heading_rad` (any angle; it is wrapped).
  static robot_state at(double x_m, double y_m, double heading_rad) noexcept {
    robot_state s;
    s.x_m = x_m;
    s.y_m = y_m;
    s.heading_rad = wrap_rad(heading_rad);
    s.heading_cos = std::cos(s.heading_rad);
    s.heading_sin = std::sin(s.heading_rad);
    return s;
  }

  double speed_mps() const noexcept { return 0.5 * (left_mps + right_mps); }
  double turn_rate_rps(double wheel_separation_m) const noexcept {
    return (right_mps - left_mps) / wheel_separation_m;
  }
};

/// Moves `current` towards `target` by at most `max_step` (infinity: jumps to it).
inline double approach(double current, double target, double max_step) noexcept {
  return std::clamp(target, current - max_step, current + max_step);
}

/// Moves the robot along the exact arc of its current wheel speeds for `dt_s`, given the
/// precomputed `half_turn_per_mps` = dt_s / (2 wheel_separation_m): half the heading change per
/// m/s of wheel speed difference.
inline void integrate_robot_scaled(robot_state& r, double dt_s, double half_turn_per_mps) noexcept {
  const double v = 0.5 * (r.left_mps + r.right_mps);
  const double h = (r.right_mps - r.left_mps) * half_turn_per_mps;
  const sinc_pair t = sinc_sin_cos(h);
  // Heading halfway through the step: the direction of the chord.
  const double mid_cos = r.heading_cos * t.cos - r.heading_sin * t.sin;
  const double mid_sin = r.heading_sin * t.cos + r.heading_cos * t.sin;
  const double chord = v * dt_s * t.sinc;
  r.x_m += chord * mid_cos;
  r.y_m += chord * mid_sin;
  double c = mid_cos * t.cos - mid_sin * t.sin;
  double s = mid_sin * t.cos + mid_cos * t.sin;
  // One Newton step back to unit length stops rounding from accumulating in the rotation.
  const double k = 1.5 - 0.5 * (c * c + s * s);
  r.heading_cos = c * k;
  r.heading_sin = s * k;
  double a = r.heading_rad + 2.0 * h;
  if (a > pi) a -= 2.0 * pi;
  if (a <= -pi) a += 2.0 * pi;
  r.heading_rad = std::abs(a) > pi ? wrap_rad(a) : a;
}

/// Moves the robot along the exact arc of its current wheel speeds for `dt_s`.
inline void integrate_robot(robot_state& r, double wheel_separation_m, double dt_s) noexcept {
  integrate_robot_scaled(r, dt_s, dt_s / (2.0 * wheel_separation_m));
}

/// Half the extent of the robot square (half side `half_size_m`) along the unit direction
/// (nx, ny): how far its corners reach from the centre towards a wall with that normal.
inline double square_extent(const robot_state& r, double half_size_m, double nx,
                            double ny) noexcept {
  const double along = nx * r.heading_cos + ny * r.heading_sin;
  const double across = -nx * r.heading_sin + ny * r.heading_cos;
  return half_size_m * (std::abs(along) + std::abs(across));
}

}  // namespace gnp::sim

#pragma once
// Helpers shared by the simulator tests.

#include <algorithm>

#include "sim/field.hpp"
#include "sim/robot.hpp"
#include "sim/world.hpp"

namespace gnp::sim::testing {

/// The smallest gap between the robot body and any wall (negative: penetration).
inline double robot_gap(const world& w) {
  double gap = 1e9;
  for (const wall& x : w.field())
    gap = std::min(gap, x.distance(w.robot().x_m, w.robot().y_m) -
                            square_extent(w.robot(), 0.5 * w.def().robot_size_m, x.nx, x.ny));
  return gap;
}

/// The smallest gap between the ball and any wall (negative: penetration).
inline double ball_gap(const world& w) {
  double gap = 1e9;
  for (const wall& x : w.field())
    gap = std::min(gap, x.distance(w.ball().x_m, w.ball().y_m) - w.def().ball_radius_m);
  return gap;
}

/// A ball far from everything, at rest.
inline ball_state parked_ball() {
  return ball_state{1.40, 1.20, 0.0, 0.0};
}

}  // namespace gnp::sim::testing

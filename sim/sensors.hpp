#pragma once
// The robot's sensors, robot-centred, in degrees at the API edge.
//
// - ball_angle_deg: direction of the ball centre seen from the robot centre, measured from the
//   heading, in (-180, 180], positive counter-clockwise (a ball to the left of the heading is
//   positive; a ball straight behind reads +180);
// - ball_distance_m: robot centre to ball centre;
// - nearest wall: the wall whose line is closest to the robot centre (the first in id order on a
//   tie); wall_distance_m is that distance and wall_angle_deg the direction of the wall's closest
//   point (the foot of the perpendicular), measured like the ball angle;
// - wall_clearance_m: the gap between the robot square and the closest wall, >= 0;
// - heading_deg: absolute heading in the field frame, (-180, 180], 0 along +x (towards wall 2),
//   90 towards wall 3;
// - speed_mps: forward speed of the centre (negative when reversing), turn_rate_dps.

#include "sim/ball.hpp"
#include "sim/field.hpp"
#include "sim/observation.hpp"
#include "sim/robot.hpp"

namespace gnp::sim {

/// Fills the sensor and ground-truth fields of `out` (not step, time or events).
void sense(const field& f, double half_size_m, double wheel_separation_m, const robot_state& r,
           const ball_state& b, observation& out) noexcept;

/// The ball angle (degrees, robot-centred) of a point (x, y) seen from robot `r`.
double bearing_deg(const robot_state& r, double x_m, double y_m) noexcept;

}  // namespace gnp::sim

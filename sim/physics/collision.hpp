#pragma once
// Contacts between the robot, the ball and the walls, resolved by projection and impulses.
//
// - Robot and wall: the robot is kinematic (its wheels decide its motion), so a square that
//   penetrates a wall is moved back out along the wall's normal; its wheel speeds are kept, so it
//   slides along a wall it drives into.
// - Ball and wall: the ball is moved out along the normal and, if it was moving into the wall, its
//   normal velocity is reversed and scaled by the restitution (tangential velocity kept).
// - Robot and ball: the closest point of the rotated square to the ball centre gives the contact
//   normal; the ball is moved out along it and, if the ball and the robot's contact point approach
//   each other, the relative normal velocity is reversed and scaled by the restitution. The robot
//   is treated as infinitely heavier than the ball, so only the ball changes its velocity; a
//   robot driving into the ball pushes or kicks it.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/ball.hpp"
#include "sim/field.hpp"
#include "sim/robot.hpp"

namespace gnp::sim {

/// Pushes the robot square out of every wall; returns the id of the first wall it penetrated, or
/// 0 if none.
inline int collide_robot_walls(robot_state& r, double half_size_m, const field& f) noexcept {
  // For the four axis-aligned walls the square reaches the same distance h (|cos| + |sin|)
  // towards each of them, so they reduce to bounds on x and y.
  const double ext = half_size_m * (std::abs(r.heading_cos) + std::abs(r.heading_sin));
  int first = 0;
  if (r.y_m < ext) {
    r.y_m = ext;
    first = 1;
  }
  if (r.x_m > f.width_m() - ext) {
    r.x_m = f.width_m() - ext;
    if (first == 0) first = 2;
  }
  if (r.y_m > f.height_m() - ext) {
    r.y_m = f.height_m() - ext;
    if (first == 0) first = 3;
  }
  if (r.x_m < ext) {
    r.x_m = ext;
    if (first == 0) first = 4;
  }
  for (const wall* w = f.corners_begin(); w != f.end(); ++w) {
    const double gap = w->distance(r.x_m, r.y_m) - square_extent(r, half_size_m, w->nx, w->ny);
    if (gap < 0.0) {
      r.x_m -= gap * w->nx;
      r.y_m -= gap * w->ny;
      if (first == 0) first = w->id;
    }
  }
  return first;
}

/// Pushes the ball out of every wall and bounces it; returns the id of the first wall it touched
/// while moving into it, or 0.
inline int collide_ball_walls(ball_state& b, double radius_m, double restitution,
                              const field& f) noexcept {
  int first = 0;
  auto bounce = [&first, restitution](double& v, int id) {
    v = -restitution * v;
    if (first == 0) first = id;
  };
  if (b.y_m < radius_m) {
    b.y_m = radius_m;
    if (b.vy_mps < 0.0) bounce(b.vy_mps, 1);
  }
  if (b.x_m > f.width_m() - radius_m) {
    b.x_m = f.width_m() - radius_m;
    if (b.vx_mps > 0.0) bounce(b.vx_mps, 2);
  }
  if (b.y_m > f.height_m() - radius_m) {
    b.y_m = f.height_m() - radius_m;
    if (b.vy_mps > 0.0) bounce(b.vy_mps, 3);
  }
  if (b.x_m < radius_m) {
    b.x_m = radius_m;
    if (b.vx_mps < 0.0) bounce(b.vx_mps, 4);
  }
  for (const wall* w = f.corners_begin(); w != f.end(); ++w) {
    const double gap = w->distance(b.x_m, b.y_m) - radius_m;
    if (gap < 0.0) {
      b.x_m -= gap * w->nx;
      b.y_m -= gap * w->ny;
      const double vn = b.vx_mps * w->nx + b.vy_mps * w->ny;
      if (vn < 0.0) {
        const double k = (1.0 + restitution) * vn;
        b.vx_mps -= k * w->nx;
        b.vy_mps -= k * w->ny;
        if (first == 0) first = w->id;
      }
    }
  }
  return first;
}

/// The point of the robot square (half side `half_size_m`) closest to (x, y), in the field frame,
/// and the outward unit normal there. For a point inside the square, the closest point of its
/// boundary (on the nearest face). Returns the signed distance (negative inside).
struct square_contact {
  double px_m, py_m;  ///< closest point
  double nx, ny;      ///< unit normal from the square towards (x, y)
  double distance_m;  ///< from the closest point to (x, y), negative inside the square
};
inline square_contact closest_on_square(const robot_state& r, double half_size_m, double x,
                                        double y) noexcept {
  const double c = r.heading_cos;
  const double s = r.heading_sin;
  const double dx = x - r.x_m;
  const double dy = y - r.y_m;
  const double lx = c * dx + s * dy;  // robot frame: x forwards, y to the left
  const double ly = -s * dx + c * dy;
  double qx = std::clamp(lx, -half_size_m, half_size_m);
  double qy = std::clamp(ly, -half_size_m, half_size_m);
  double nlx = 0.0;
  double nly = 0.0;
  double dist = 0.0;
  const double ex = lx - qx;
  const double ey = ly - qy;
  const double e2 = ex * ex + ey * ey;
  if (e2 > 0.0) {
    dist = std::sqrt(e2);
    nlx = ex / dist;
    nly = ey / dist;
  } else {
    // Inside: leave through the nearest face.
    const double fx = half_size_m - std::abs(lx);
    const double fy = half_size_m - std::abs(ly);
    if (fx <= fy) {
      nlx = lx < 0.0 ? -1.0 : 1.0;
      qx = nlx * half_size_m;
      dist = -fx;
    } else {
      nly = ly < 0.0 ? -1.0 : 1.0;
      qy = nly * half_size_m;
      dist = -fy;
    }
  }
  return {r.x_m + c * qx - s * qy, r.y_m + s * qx + c * qy, c * nlx - s * nly, s * nlx + c * nly,
          dist};
}

/// Resolves a robot-ball contact; returns true if they touched.
inline bool collide_robot_ball(const robot_state& r, double half_size_m, double wheel_separation_m,
                               ball_state& b, double radius_m, double restitution) noexcept {
  // Cheap rejection before the exact test: the ball is farther than the square's circumcircle.
  const double dx = b.x_m - r.x_m;
  const double dy = b.y_m - r.y_m;
  const double reach = half_size_m * std::numbers::sqrt2 + radius_m;
  if (dx * dx + dy * dy >= reach * reach) return false;
  const square_contact q = closest_on_square(r, half_size_m, b.x_m, b.y_m);
  const double pen = radius_m - q.distance_m;
  if (pen <= 0.0) return false;
  b.x_m += pen * q.nx;
  b.y_m += pen * q.ny;
  // Velocity of the robot's material point at the contact: v * heading + w x (q - centre).
  const double v = r.speed_mps();
  const double w = r.turn_rate_rps(wheel_separation_m);
  const double cvx = v * r.heading_cos - w * (q.py_m - r.y_m);
  const double cvy = v * r.heading_sin + w * (q.px_m - r.x_m);
  const double rel = (b.vx_mps - cvx) * q.nx + (b.vy_mps - cvy) * q.ny;
  if (rel < 0.0) {
    const double k = (1.0 + restitution) * rel;
    b.vx_mps -= k * q.nx;
    b.vy_mps -= k * q.ny;
  }
  return true;
}

}  // namespace gnp::sim

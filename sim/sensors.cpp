#include "sim/sensors.hpp"

#include <cmath>

#include "sim/geometry.hpp"

namespace gnp::sim {

double bearing_deg(const robot_state& r, double x_m, double y_m) noexcept {
  const double dx = x_m - r.x_m;
  const double dy = y_m - r.y_m;
  const double lx = r.heading_cos * dx + r.heading_sin * dy;
  const double ly = -r.heading_sin * dx + r.heading_cos * dy;
  const double a = std::atan2(ly, lx) * deg_per_rad;
  // atan2 returns -pi for a point straight behind with ly == -0; the convention is +180.
  return a <= -180.0 ? a + 360.0 : (a > 180.0 ? 180.0 : a);
}

void sense(const field& f, double half_size_m, double wheel_separation_m, const robot_state& r,
           const ball_state& b, observation& out) noexcept {
  const double dx = b.x_m - r.x_m;
  const double dy = b.y_m - r.y_m;
  out.ball_distance_m = std::sqrt(dx * dx + dy * dy);
  out.ball_angle_deg = bearing_deg(r, b.x_m, b.y_m);

  double heading = r.heading_rad * deg_per_rad;
  if (heading > 180.0) heading = 180.0;
  if (heading <= -180.0) heading += 360.0;
  out.heading_deg = heading;

  // Walls 1..4 first, by their coordinates; the first in id order wins a tie.
  const double ext = half_size_m * (std::abs(r.heading_cos) + std::abs(r.heading_sin));
  double d = r.y_m;
  int id = 1;
  double outward = -90.0;
  if (f.width_m() - r.x_m < d) {
    d = f.width_m() - r.x_m;
    id = 2;
    outward = 0.0;
  }
  if (f.height_m() - r.y_m < d) {
    d = f.height_m() - r.y_m;
    id = 3;
    outward = 90.0;
  }
  if (r.x_m < d) {
    d = r.x_m;
    id = 4;
    outward = 180.0;
  }
  double clearance = d - ext;
  for (const wall* w = f.corners_begin(); w != f.end(); ++w) {
    const double dc = w->distance(r.x_m, r.y_m);
    if (dc < d) {
      d = dc;
      id = w->id;
      outward = w->outward_deg;
    }
    const double g = dc - square_extent(r, half_size_m, w->nx, w->ny);
    if (g < clearance) clearance = g;
  }
  out.nearest_wall = id;
  out.wall_distance_m = d;
  double rel = outward - heading;
  if (rel > 180.0) rel -= 360.0;
  if (rel <= -180.0) rel += 360.0;
  out.wall_angle_deg = rel;
  out.wall_clearance_m = clearance > 0.0 ? clearance : 0.0;

  out.speed_mps = r.speed_mps();
  out.turn_rate_dps = r.turn_rate_rps(wheel_separation_m) * deg_per_rad;
  out.robot_x_m = r.x_m;
  out.robot_y_m = r.y_m;
  out.left_wheel_mps = r.left_mps;
  out.right_wheel_mps = r.right_mps;
  out.ball_x_m = b.x_m;
  out.ball_y_m = b.y_m;
  out.ball_vx_mps = b.vx_mps;
  out.ball_vy_mps = b.vy_mps;
}

}  // namespace gnp::sim

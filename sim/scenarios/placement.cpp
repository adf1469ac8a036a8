#include "sim/scenarios/placement.hpp"

#include <sstream>

#include "core/error.hpp"

namespace gnp::sim {

namespace {
std::string show_value(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
}  // namespace

placement::placement(const world_def& world, double margin_m, double min_separation_m)
    : m_world(world),
      m_field(world.field_width_m, world.field_height_m, world.corner_size_m, world.goal_width_m),
      m_min_separation_m(min_separation_m),
      m_robot_reach_m(0.5 * world.robot_size_m * std::numbers::sqrt2 + margin_m),
      m_ball_reach_m(world.ball_radius_m + margin_m) {
  const double shorter = std::min(world.field_width_m, world.field_height_m);
  if (2.0 * m_robot_reach_m >= shorter)
    throw input_error("margin_m", "the robot and a margin of " + show_value(margin_m) +
                                      " m do not fit the field, got " + show_value(margin_m));
  const double longer = std::max(world.field_width_m, world.field_height_m);
  if (min_separation_m >= longer)
    throw input_error("min_separation_m", "must be < the longer side of the field, got " +
                                              show_value(min_separation_m));
}

robot_state placement::robot(gnp::rng& r) const {
  const double lo = m_robot_reach_m;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double x = r.uniform(lo, m_world.field_width_m - lo);
    const double y = r.uniform(lo, m_world.field_height_m - lo);
    const double heading = r.uniform(-pi, pi);
    bool inside = true;
    for (const wall& w : m_field)
      inside = inside && w.distance(x, y) >= lo;
    if (inside) return robot_state::at(x, y, heading);
  }
  return robot_state::at(0.5 * m_world.field_width_m, 0.5 * m_world.field_height_m, 0.0);
}

bool placement::fits_ball(double x, double y) const noexcept {
  for (const wall& w : m_field)
    if (w.distance(x, y) < m_ball_reach_m) return false;
  return true;
}

ball_state placement::ball(gnp::rng& r, const robot_state& robot) const {
  const double lo = m_ball_reach_m;
  ball_state best{0.5 * m_world.field_width_m, 0.5 * m_world.field_height_m, 0.0, 0.0};
  double best_d2 = -1.0;
  const double sep2 = m_min_separation_m * m_min_separation_m;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double x = r.uniform(lo, m_world.field_width_m - lo);
    const double y = r.uniform(lo, m_world.field_height_m - lo);
    if (!fits_ball(x, y)) continue;
    const double d2 = (x - robot.x_m) * (x - robot.x_m) + (y - robot.y_m) * (y - robot.y_m);
    if (d2 >= sep2) return {x, y, 0.0, 0.0};
    if (d2 > best_d2) {
      best_d2 = d2;
      best = {x, y, 0.0, 0.0};
    }
  }
  return best;
}

ball_state placement::ball_near_wall(gnp::rng& r, const robot_state& robot, int wall_id,
                                     double near_m, double far_m) const {
  const double w = m_world.field_width_m;
  const double h = m_world.field_height_m;
  // Clear of the corner triangles and of the perpendicular walls.
  const double lo = m_ball_reach_m + m_world.corner_size_m;
  ball_state best{0.5 * w, 0.5 * h, 0.0, 0.0};
  double best_d2 = -1.0;
  const double sep2 = m_min_separation_m * m_min_separation_m;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double d = r.uniform(near_m, far_m);
    double x = 0.0;
    double y = 0.0;
    if (wall_id == 1 || wall_id == 3) {
      x = r.uniform(lo, w - lo);
      y = wall_id == 1 ? d : h - d;
    } else {
      y = r.uniform(lo, h - lo);
      x = wall_id == 4 ? d : w - d;
    }
    const double d2 = (x - robot.x_m) * (x - robot.x_m) + (y - robot.y_m) * (y - robot.y_m);
    if (d2 >= sep2) return {x, y, 0.0, 0.0};
    if (d2 > best_d2) {
      best_d2 = d2;
      best = {x, y, 0.0, 0.0};
    }
  }
  return best;
}

}  // namespace gnp::sim

#include "sim/field.hpp"

#include <cmath>
#include <numbers>

namespace gnp::sim {

field::field(double width_m, double height_m, double corner_m, double goal_width_m) noexcept
    : m_width_m(width_m), m_height_m(height_m), m_goal_width_m(goal_width_m) {
  auto add = [this](int id, double nx, double ny, double offset, double outward_deg) {
    m_walls[m_count++] = wall{id, nx, ny, offset, outward_deg};
  };
  add(1, 0.0, 1.0, 0.0, -90.0);
  add(2, -1.0, 0.0, -width_m, 0.0);
  add(3, 0.0, -1.0, -height_m, 90.0);
  add(4, 1.0, 0.0, 0.0, 180.0);
  if (corner_m > 0.0) {
    // A corner line cuts the legs at distance corner_m from the corner; its distance from the
    // corner point is corner_m / sqrt(2).
    const double k = 1.0 / std::numbers::sqrt2;
    const double c = corner_m * k;
    add(5, k, k, c, -135.0);
    add(6, -k, k, c - width_m * k, -45.0);
    add(7, -k, -k, c - (width_m + height_m) * k, 45.0);
    add(8, k, -k, c - height_m * k, 135.0);
  }
}

const wall* field::find(int id) const noexcept {
  for (const wall& w : *this)
    if (w.id == id) return &w;
  return nullptr;
}

const wall& field::nearest(double x, double y, double& distance_m) const noexcept {
  std::size_t best = 0;
  double best_d = m_walls[0].distance(x, y);
  for (std::size_t i = 1; i < m_count; ++i) {
    const double d = m_walls[i].distance(x, y);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  distance_m = best_d;
  return m_walls[best];
}

int field::goal_at(int wall_id, double y) const noexcept {
  if (m_goal_width_m <= 0.0 || (wall_id != 2 && wall_id != 4)) return 0;
  return std::abs(y - 0.5 * m_height_m) <= 0.5 * m_goal_width_m ? wall_id : 0;
}

}  // namespace gnp::sim

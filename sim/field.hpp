#pragma once
// The field's walls as half-planes.
//
// The playing area is convex: the intersection of the half-planes n . p >= offset of its walls,
// with n the unit normal pointing into the field. So a point's distance to the boundary is the
// smallest of its distances to the wall lines, and pushing a body out along a wall's normal never
// pushes it through another wall it could touch at the same time.

#include <array>
#include <cstddef>

namespace gnp::sim {

struct wall {
  int id = 0;       ///< 1 bottom, 2 right, 3 top, 4 left; 5..8 corners (see world.hpp)
  double nx = 0.0;  ///< unit normal into the field
  double ny = 0.0;
  double offset_m = 0.0;     ///< n . p == offset_m on the wall line
  double outward_deg = 0.0;  ///< field-frame direction from the field towards the wall (-n)

  /// Signed distance of (x, y) from the wall line, positive inside the field.
  double distance(double x, double y) const noexcept { return nx * x + ny * y - offset_m; }
};

class field {
 public:
  static constexpr std::size_t max_walls = 8;

  field() = default;
  /// A width_m x height_m field, corners cut by triangles with legs corner_m (0: none), goal
  /// mouths of goal_width_m centred on walls 2 and 4 (0: none). Sizes are checked by
  /// `validate(world_def)`, not here.
  field(double width_m, double height_m, double corner_m, double goal_width_m) noexcept;

  double width_m() const noexcept { return m_width_m; }
  double height_m() const noexcept { return m_height_m; }
  double goal_width_m() const noexcept { return m_goal_width_m; }

  std::size_t size() const noexcept { return m_count; }
  const wall* begin() const noexcept { return m_walls.data(); }
  const wall* end() const noexcept { return m_walls.data() + m_count; }
  /// The corner walls (ids 5..8), empty without corners; walls 1..4 always come first.
  const wall* corners_begin() const noexcept {
    return m_walls.data() + (m_count < 4 ? m_count : 4);
  }
  /// The wall with this id (1..4 always, 5..8 with corners); nullptr otherwise.
  const wall* find(int id) const noexcept;

  /// The wall nearest to (x, y) (the first in id order on a tie) and its distance.
  const wall& nearest(double x, double y, double& distance_m) const noexcept;

  /// The goal (2 or 4) whose mouth contains the point (x, y) lying at the line of wall 2 or 4,
  /// or 0. Always 0 without goals.
  int goal_at(int wall_id, double y) const noexcept;

 private:
  std::array<wall, max_walls> m_walls{};
  std::size_t m_count = 0;
  double m_width_m = 0.0;
  double m_height_m = 0.0;
  double m_goal_width_m = 0.0;
};

}  // namespace gnp::sim

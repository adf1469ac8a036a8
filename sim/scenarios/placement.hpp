#pragma once
// Seeded placement of the robot and the ball inside the field, shared by the scenarios.

#include "core/rng.hpp"
#include "sim/ball.hpp"
#include "sim/field.hpp"
#include "sim/robot.hpp"
#include "sim/world.hpp"

namespace gnp::sim {

class placement {
 public:
  /// `margin_m`: least gap between a wall and the robot body (at any heading) or the ball;
  /// `min_separation_m`: least distance between robot centre and ball centre. Throws
  /// `gnp::input_error` (relative to the scenario's params) if nothing can fit.
  placement(const world_def& world, double margin_m, double min_separation_m);

  /// A robot at rest at a uniform position and heading.
  robot_state robot(gnp::rng& r) const;
  /// A ball at rest at a uniform position at least min_separation_m from the robot. After 1000
  /// rejected draws, the draw farthest from the robot is kept.
  ball_state ball(gnp::rng& r, const robot_state& robot) const;
  /// The same, inside a band along wall `wall_id` (1..4): the ball centre at a distance from the
  /// wall line uniform in [near_m, far_m], and along the wall clear of the corners by margin_m.
  ball_state ball_near_wall(gnp::rng& r, const robot_state& robot, int wall_id, double near_m,
                            double far_m) const;

  const world_def& world() const noexcept { return m_world; }
  double min_separation_m() const noexcept { return m_min_separation_m; }

 private:
  bool fits_ball(double x, double y) const noexcept;

  world_def m_world;
  gnp::sim::field m_field;
  double m_min_separation_m;
  double m_robot_reach_m;  ///< half diagonal of the robot + margin
  double m_ball_reach_m;   ///< ball radius + margin
};

}  // namespace gnp::sim

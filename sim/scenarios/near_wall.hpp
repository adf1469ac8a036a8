#pragma once
// Scenarios with the ball close to a wall, for wall-avoidance training and tests.
//
// - `near-wall`: the ball centre within `max_distance_m` (default 0.12 m) of one of walls 1..4,
//   the wall drawn with probability proportional to its length; respawns likewise.
// - `close-to-wall-k` (k = 1..4): the ball centre within `max_distance_m` (default 0.05 m) of
//   wall k; respawns likewise.
// In both the ball touches no wall (its centre is at least one radius from the line), lies clear
// of the corners by `margin_m`, and the robot starts at a uniform place and heading at least
// `robot_margin_m` from the walls and `min_separation_m` from the ball.

#include "sim/scenario.hpp"
#include "sim/scenarios/placement.hpp"

namespace gnp::sim {

class near_wall_scenario final : public scenario {
 public:
  /// `wall_id` 1..4, or 0 for any of the four. Throws `gnp::input_error` at `max_distance_m` if it
  /// is smaller than the ball radius, or at a margin if nothing fits.
  near_wall_scenario(const world_def& world, int wall_id, double max_distance_m, double margin_m,
                     double robot_margin_m, double min_separation_m);

  start_state start(std::uint64_t seed, std::uint64_t episode_index) const override;
  ball_state respawn(gnp::rng& r, const robot_state& robot) const override;

 private:
  placement m_robot_place;
  placement m_ball_place;
  int m_wall_id;
  double m_near_m;
  double m_far_m;
};

}  // namespace gnp::sim

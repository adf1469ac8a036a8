#pragma once
// What a controller sees at the start of a control step, and what happened during the step that
// led to it.
//
// A plain struct of numbers, cheap to copy, filled by the episode runner after every control
// step. Sensor conventions (see docs/simulator.md):
// - angles are in degrees in (-180, 180], positive counter-clockwise;
// - robot-centred angles are measured from the robot's heading, so a ball to the left of the
//   heading has a positive angle and a ball straight behind has +180;
// - the field frame has x to the right (towards wall 2), y up (towards wall 3) and heading 0
//   along +x; walls are 1 bottom (y = 0), 2 right (x = W), 3 top (y = H), 4 left (x = 0).

#include <cstdint>

namespace gnp::sim {

/// Events of one control step (all its physics substeps). Flags are true when the event
/// happened at least once during the step.
struct step_events {
  bool ball_reached = false;      ///< the ball came within reach (see episode.hpp for "reach")
  bool ball_respawned = false;    ///< after a reach, the ball was placed somewhere new
  bool wall_contact = false;      ///< the robot touched or was pushed out of a wall
  bool ball_contact = false;      ///< the robot touched the ball (a push or a kick)
  bool ball_wall_bounce = false;  ///< the ball bounced off a wall
  bool episode_end = false;       ///< this was the last step of the episode
  int contact_wall = 0;           ///< the wall (1..8) of the robot's first wall contact, or 0
  int goal = 0;                   ///< with goals: the wall (2 or 4) whose goal the ball hit, or 0
};

struct observation {
  // Sensors, robot-centred.
  double ball_angle_deg = 0.0;    ///< direction of the ball centre from the robot heading
  double ball_distance_m = 0.0;   ///< robot centre to ball centre
  double wall_angle_deg = 0.0;    ///< direction of the nearest wall (its closest point)
  double wall_distance_m = 0.0;   ///< robot centre to the nearest wall line
  double wall_clearance_m = 0.0;  ///< robot body (rotated square) to the closest wall, >= 0
  double heading_deg = 0.0;       ///< absolute heading in the field frame, 0 = +x
  double speed_mps = 0.0;         ///< forward speed of the robot centre, < 0 when reversing
  double turn_rate_dps = 0.0;     ///< heading rate, degrees per second, CCW +
  int nearest_wall = 1;           ///< the wall (1..8) the wall sensors refer to

  // Ground truth in the field frame, for fitness functions, traces and logs.
  double robot_x_m = 0.0;
  double robot_y_m = 0.0;
  double left_wheel_mps = 0.0;  ///< wheel speeds actually applied during the last step
  double right_wheel_mps = 0.0;
  double ball_x_m = 0.0;
  double ball_y_m = 0.0;
  double ball_vx_mps = 0.0;
  double ball_vy_mps = 0.0;

  // Time.
  std::uint64_t step = 0;  ///< control steps done so far in this episode (0 before the first)
  double time_s = 0.0;     ///< step * dt

  step_events events;  ///< what happened during the step that led to this observation
};

}  // namespace gnp::sim

#pragma once
// Per-step features: the fixed, documented set of numbers a config-defined fuzzy fitness function
// (`fuzzy-rules`, `ball-pursuit-fuzzy`) may feed to its rule base, each computed from one step
// (`before` and `after`) without allocating.
//
//   name                    value                                                    unit
//   ball_angle_deg          after.ball_angle_deg                                     deg
//   abs_ball_angle_deg      |after.ball_angle_deg|                                   deg
//   ball_distance_m         after.ball_distance_m                                    m
//   ball_distance_change_m  after.ball_distance_m - before.ball_distance_m           m per step
//   ball_approach_mps       (before.ball_distance_m - after.ball_distance_m)
//                           / (after.time_s - before.time_s); > 0 when approaching   m/s
//   wall_angle_deg          after.wall_angle_deg                                     deg
//   abs_wall_angle_deg      |after.wall_angle_deg|                                   deg
//   wall_distance_m         after.wall_distance_m (robot centre to the wall line)    m
//   wall_clearance_m        after.wall_clearance_m (robot body to the wall)          m
//   forward_speed_mps       after.speed_mps (< 0 reversing)                          m/s
//   abs_turn_rate_dps       |after.turn_rate_dps|                                    deg/s
//   wall_contact            1 if the step had a robot-wall contact, else 0           -
//   close_to_wall           1 if after.wall_clearance_m < close_m, else 0            -
//   ball_contact            1 if the step had a robot-ball contact, else 0           -
//
// The two distance-change features are undefined on a step where the ball was reached or
// respawned (`after` measures the new ball, so the distance jumps); `defined()` says so and the
// fitness functions skip that step's score.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "sim/observation.hpp"

namespace gnp::fitness {

enum class step_feature {
  ball_angle_deg,
  abs_ball_angle_deg,
  ball_distance_m,
  ball_distance_change_m,
  ball_approach_mps,
  wall_angle_deg,
  abs_wall_angle_deg,
  wall_distance_m,
  wall_clearance_m,
  forward_speed_mps,
  abs_turn_rate_dps,
  wall_contact,
  close_to_wall,
  ball_contact,
};

inline constexpr std::array<std::string_view, 14> step_feature_names = {
    "ball_angle_deg",    "abs_ball_angle_deg", "ball_distance_m",    "ball_distance_change_m",
    "ball_approach_mps", "wall_angle_deg",     "abs_wall_angle_deg", "wall_distance_m",
    "wall_clearance_m",  "forward_speed_mps",  "abs_turn_rate_dps",  "wall_contact",
    "close_to_wall",     "ball_contact"};

inline std::string_view name_of(step_feature f) noexcept {
  return step_feature_names[static_cast<std::size_t>(f)];
}

/// The feature called `name`, or nothing.
inline std::optional<step_feature> find_step_feature(std::string_view name) noexcept {
  for (std::size_t i = 0; i < step_feature_names.size(); ++i)
    if (step_feature_names[i] == name) return static_cast<step_feature>(i);
  return std::nullopt;
}

/// The known names, comma-separated, for error messages.
inline std::string known_step_features() {
  std::string out;
  for (const std::string_view n : step_feature_names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

/// False for a feature that has no meaningful value on this step (see the table).
inline bool defined(step_feature f, const sim::observation& after) noexcept {
  const bool jump = after.events.ball_reached || after.events.ball_respawned;
  return !(jump &&
           (f == step_feature::ball_distance_change_m || f == step_feature::ball_approach_mps));
}

/// The feature's value for one step; `close_m` is the clearance under which the robot counts as
/// close to a wall.
inline double step_feature_value(step_feature f, const sim::observation& before,
                                 const sim::observation& after, double close_m) noexcept {
  switch (f) {
    case step_feature::ball_angle_deg:
      return after.ball_angle_deg;
    case step_feature::abs_ball_angle_deg:
      return after.ball_angle_deg < 0.0 ? -after.ball_angle_deg : after.ball_angle_deg;
    case step_feature::ball_distance_m:
      return after.ball_distance_m;
    case step_feature::ball_distance_change_m:
      return after.ball_distance_m - before.ball_distance_m;
    case step_feature::ball_approach_mps: {
      const double dt = after.time_s - before.time_s;
      return dt > 0.0 ? (before.ball_distance_m - after.ball_distance_m) / dt : 0.0;
    }
    case step_feature::wall_angle_deg:
      return after.wall_angle_deg;
    case step_feature::abs_wall_angle_deg:
      return after.wall_angle_deg < 0.0 ? -after.wall_angle_deg : after.wall_angle_deg;
    case step_feature::wall_distance_m:
      return after.wall_distance_m;
    case step_feature::wall_clearance_m:
      return after.wall_clearance_m;
    case step_feature::forward_speed_mps:
      return after.speed_mps;
    case step_feature::abs_turn_rate_dps:
      return after.turn_rate_dps < 0.0 ? -after.turn_rate_dps : after.turn_rate_dps;
    case step_feature::wall_contact:
      return after.events.wall_contact ? 1.0 : 0.0;
    case step_feature::close_to_wall:
      return after.wall_clearance_m < close_m ? 1.0 : 0.0;
    case step_feature::ball_contact:
      return after.events.ball_contact ? 1.0 : 0.0;
  }
  return 0.0;
}

}  // namespace gnp::fitness

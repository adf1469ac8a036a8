#pragma once
// The world: its definition (`world_def`, every constant with its unit) and the simulated state
// of one field with one robot and one ball, stepped at a fixed control rate.
//
// Defaults follow the FIRA MiroSot small league: a 1.50 m x 1.30 m field, a 7.5 cm square
// differential-drive robot and a golf ball. Walls are numbered 1 bottom (y = 0), 2 right
// (x = W), 3 top (y = H) and 4 left (x = 0); optional 45-degree corner triangles add walls 5
// (bottom-left), 6 (bottom-right), 7 (top-right) and 8 (top-left). See docs/simulator.md.
//
// One control step runs `substeps` physics substeps of dt_s / substeps each, every substep in
// this fixed order:
//   1. wheel speeds move towards their targets (at most wheel_accel_limit_mps2 * dt, if set);
//   2. the robot moves along the exact arc of its wheel speeds;
//   3. the robot square is pushed out of every wall it penetrates (a wall contact event);
//   4. the ball rolls with constant deceleration mu * g and snaps to rest below a small speed;
//   5. the ball is pushed out of the robot square and bounces off it (restitution, the robot
//      treated as infinitely heavy);
//   6. the ball is pushed out of every wall and bounces (restitution), so it never leaves the
//      field even when the robot squeezes it against a wall.
// Double precision, no global state: two worlds with the same definition and the same inputs
// produce the same bytes.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/schema.hpp"
#include "sim/ball.hpp"
#include "sim/command.hpp"
#include "sim/field.hpp"
#include "sim/observation.hpp"
#include "sim/robot.hpp"

namespace gnp::sim {

struct world_def {
  // Field.
  double field_width_m = 1.50;   ///< along x, between walls 4 and 2
  double field_height_m = 1.30;  ///< along y, between walls 1 and 3
  double corner_size_m = 0.0;    ///< leg of the corner triangles; 0: square corners (FIRA: 0.07)
  double goal_width_m = 0.0;     ///< goal mouth centred on walls 2 and 4; 0: no goals (FIRA: 0.40)

  // Robot.
  double robot_size_m = 0.075;          ///< side of the square body
  double wheel_separation_m = 0.075;    ///< distance between the wheel contact points
  double wheel_speed_limit_mps = 1.0;   ///< |wheel speed| limit
  double wheel_accel_limit_mps2 = 0.0;  ///< |wheel acceleration| limit; 0: unlimited

  // Ball.
  double ball_radius_m = 0.02135;
  double ball_rolling_friction = 0.03;  ///< mu; the rolling deceleration is mu * gravity
  double gravity_mps2 = 9.81;
  double ball_rest_speed_mps = 0.005;   ///< below this speed the ball snaps to rest
  double ball_wall_restitution = 0.6;   ///< normal speed ratio after a wall bounce
  double ball_robot_restitution = 0.7;  ///< normal relative speed ratio after a robot contact

  // Time.
  double dt_s = 1.0 / 60.0;  ///< control step (60 Hz)
  int substeps = 1;          ///< physics substeps per control step

  friend bool operator==(const world_def&, const world_def&) = default;
};

/// Checks a definition; throws `gnp::input_error` naming `path.field` and the bad value, e.g.
/// `world.field_width_m: must be > 0, got 0`, for a non-positive size or time step, a robot or
/// ball that does not fit the field, corners or goals that do not fit, a restitution outside
/// [0, 1] or fewer than 1 substep.
void validate(const world_def& def, const std::string& path = "world");

/// The parameter schema of a world definition (every field of `world_def`, its default and doc).
const gnp::schema& world_schema();

/// A validated definition from a JSON object (null: the defaults); errors carry `path`.
world_def world_def_from_json(const nlohmann::json& j, const std::string& path = "world");
nlohmann::json to_json(const world_def& def);

/// One field, one robot, one ball.
class world {
 public:
  /// Validates `def` (throws `gnp::input_error` at `world`). Robot and ball start at rest, the
  /// robot at the centre heading along +x and the ball halfway to wall 2.
  explicit world(const world_def& def);

  const world_def& def() const noexcept { return m_def; }
  const gnp::sim::field& field() const noexcept { return m_field; }
  const robot_state& robot() const noexcept { return m_robot; }
  const ball_state& ball() const noexcept { return m_ball; }

  /// Places robot and ball (no validation here; see scenario.hpp for checked starts).
  void reset(const robot_state& robot, const ball_state& ball) noexcept;
  void set_ball(const ball_state& ball) noexcept { m_ball = ball; }

  /// Advances one control step towards the wheel speeds `target` (clamped to the limit) and
  /// returns what happened (wall contacts, ball contacts and bounces; reach and episode flags
  /// are the episode runner's).
  step_events step(const wheel_speeds& target) noexcept;
  /// The same for a command, converted with `to_wheel_speeds`.
  step_events step(const command& c) noexcept;

  /// Fills the sensor and ground-truth fields of `out` (not step, time or events).
  void sense(observation& out) const noexcept;

 private:
  world_def m_def;
  gnp::sim::field m_field;
  robot_state m_robot;
  ball_state m_ball;
  double m_sub_dt_s;
  double m_half_size_m;
  double m_ball_decel_mps2;
  double m_max_wheel_step_mps;  ///< per substep; infinity when unlimited
  double m_half_turn_per_mps;   ///< sub_dt / (2 wheel separation)
};

}  // namespace gnp::sim

#include "sim/world.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "sim/physics/collision.hpp"
#include "sim/sensors.hpp"

namespace gnp::sim {

namespace {

std::string show(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

void positive(double x, const std::string& path, const char* key) {
  if (!(x > 0.0) || !std::isfinite(x))
    throw input_error(join_path(path, key), "must be > 0, got " + show(x));
}

void non_negative(double x, const std::string& path, const char* key) {
  if (!(x >= 0.0) || !std::isfinite(x))
    throw input_error(join_path(path, key), "must be >= 0, got " + show(x));
}

void unit_interval(double x, const std::string& path, const char* key) {
  if (!(x >= 0.0 && x <= 1.0))
    throw input_error(join_path(path, key), "must be in [0, 1], got " + show(x));
}

}  // namespace

void validate(const world_def& d, const std::string& path) {
  positive(d.field_width_m, path, "field_width_m");
  positive(d.field_height_m, path, "field_height_m");
  positive(d.robot_size_m, path, "robot_size_m");
  positive(d.wheel_separation_m, path, "wheel_separation_m");
  positive(d.wheel_speed_limit_mps, path, "wheel_speed_limit_mps");
  non_negative(d.wheel_accel_limit_mps2, path, "wheel_accel_limit_mps2");
  positive(d.ball_radius_m, path, "ball_radius_m");
  non_negative(d.ball_rolling_friction, path, "ball_rolling_friction");
  non_negative(d.gravity_mps2, path, "gravity_mps2");
  non_negative(d.ball_rest_speed_mps, path, "ball_rest_speed_mps");
  unit_interval(d.ball_wall_restitution, path, "ball_wall_restitution");
  unit_interval(d.ball_robot_restitution, path, "ball_robot_restitution");
  positive(d.dt_s, path, "dt_s");
  if (d.substeps < 1)
    throw input_error(join_path(path, "substeps"),
                      "must be >= 1, got " + std::to_string(d.substeps));
  non_negative(d.corner_size_m, path, "corner_size_m");
  non_negative(d.goal_width_m, path, "goal_width_m");

  const double shorter = std::min(d.field_width_m, d.field_height_m);
  const std::string field_size = show(d.field_width_m) + " x " + show(d.field_height_m) + " m";
  // The robot must be able to turn in place: its diagonal has to fit across the field.
  if (d.robot_size_m * std::numbers::sqrt2 >= shorter)
    throw input_error(join_path(path, "robot_size_m"),
                      "robot (diagonal " + show(d.robot_size_m * std::numbers::sqrt2) +
                          " m) does not fit the field (" + field_size + "), got " +
                          show(d.robot_size_m));
  if (2.0 * d.ball_radius_m >= shorter)
    throw input_error(
        join_path(path, "ball_radius_m"),
        "ball does not fit the field (" + field_size + "), got " + show(d.ball_radius_m));
  if (d.corner_size_m >= 0.5 * shorter)
    throw input_error(join_path(path, "corner_size_m"), "must be < half the shorter side (" +
                                                            show(0.5 * shorter) + " m), got " +
                                                            show(d.corner_size_m));
  if (d.goal_width_m > d.field_height_m - 2.0 * d.corner_size_m)
    throw input_error(join_path(path, "goal_width_m"),
                      "goal does not fit wall 2 between the corners, got " + show(d.goal_width_m));
}

const gnp::schema& world_schema() {
  static const gnp::schema s = [] {
    const world_def d;
    gnp::schema out;
    out.number("field_width_m", d.field_width_m, {}, {}, "field length along x (walls 4 to 2), m")
        .number("field_height_m", d.field_height_m, {}, {}, "field width along y (walls 1 to 3), m")
        .number("corner_size_m", d.corner_size_m, 0.0, {},
                "leg of the 45-degree corner triangles, m; 0: square corners (FIRA: 0.07)")
        .number("goal_width_m", d.goal_width_m, 0.0, {},
                "goal mouth on walls 2 and 4, m; 0: no goals (FIRA: 0.40)")
        .number("robot_size_m", d.robot_size_m, {}, {}, "side of the square robot, m")
        .number("wheel_separation_m", d.wheel_separation_m, {}, {},
                "distance between the wheels, m")
        .number("wheel_speed_limit_mps", d.wheel_speed_limit_mps, {}, {},
                "limit of |wheel speed|, m/s")
        .number("wheel_accel_limit_mps2", d.wheel_accel_limit_mps2, 0.0, {},
                "limit of |wheel acceleration|, m/s^2; 0: unlimited")
        .number("ball_radius_m", d.ball_radius_m, {}, {}, "ball radius, m (golf ball)")
        .number("ball_rolling_friction", d.ball_rolling_friction, 0.0, {},
                "rolling friction coefficient mu; deceleration mu * g")
        .number("gravity_mps2", d.gravity_mps2, 0.0, {}, "gravity, m/s^2")
        .number("ball_rest_speed_mps", d.ball_rest_speed_mps, 0.0, {},
                "the ball snaps to rest below this speed, m/s")
        .number("ball_wall_restitution", d.ball_wall_restitution, 0.0, 1.0,
                "normal speed ratio of a ball-wall bounce")
        .number("ball_robot_restitution", d.ball_robot_restitution, 0.0, 1.0,
                "normal relative speed ratio of a ball-robot contact")
        .number("dt_s", d.dt_s, {}, {}, "control step, s (60 Hz)")
        .integer("substeps", d.substeps, 1, 1000, "physics substeps per control step");
    return out;
  }();
  return s;
}

world_def world_def_from_json(const nlohmann::json& j, const std::string& path) {
  const nlohmann::json r = world_schema().resolve(j, path);
  world_def d;
  d.field_width_m = r.at("field_width_m").get<double>();
  d.field_height_m = r.at("field_height_m").get<double>();
  d.corner_size_m = r.at("corner_size_m").get<double>();
  d.goal_width_m = r.at("goal_width_m").get<double>();
  d.robot_size_m = r.at("robot_size_m").get<double>();
  d.wheel_separation_m = r.at("wheel_separation_m").get<double>();
  d.wheel_speed_limit_mps = r.at("wheel_speed_limit_mps").get<double>();
  d.wheel_accel_limit_mps2 = r.at("wheel_accel_limit_mps2").get<double>();
  d.ball_radius_m = r.at("ball_radius_m").get<double>();
  d.ball_rolling_friction = r.at("ball_rolling_friction").get<double>();
  d.gravity_mps2 = r.at("gravity_mps2").get<double>();
  d.ball_rest_speed_mps = r.at("ball_rest_speed_mps").get<double>();
  d.ball_wall_restitution = r.at("ball_wall_restitution").get<double>();
  d.ball_robot_restitution = r.at("ball_robot_restitution").get<double>();
  d.dt_s = r.at("dt_s").get<double>();
  d.substeps = static_cast<int>(r.at("substeps").get<long long>());
  validate(d, path);
  return d;
}

nlohmann::json to_json(const world_def& d) {
  return {{"field_width_m", d.field_width_m},
          {"field_height_m", d.field_height_m},
          {"corner_size_m", d.corner_size_m},
          {"goal_width_m", d.goal_width_m},
          {"robot_size_m", d.robot_size_m},
          {"wheel_separation_m", d.wheel_separation_m},
          {"wheel_speed_limit_mps", d.wheel_speed_limit_mps},
          {"wheel_accel_limit_mps2", d.wheel_accel_limit_mps2},
          {"ball_radius_m", d.ball_radius_m},
          {"ball_rolling_friction", d.ball_rolling_friction},
          {"gravity_mps2", d.gravity_mps2},
          {"ball_rest_speed_mps", d.ball_rest_speed_mps},
          {"ball_wall_restitution", d.ball_wall_restitution},
          {"ball_robot_restitution", d.ball_robot_restitution},
          {"dt_s", d.dt_s},
          {"substeps", d.substeps}};
}

world::world(const world_def& def) : m_def(def) {
  validate(m_def, "world");
  m_field =
      gnp::sim::field(def.field_width_m, def.field_height_m, def.corner_size_m, def.goal_width_m);
  m_sub_dt_s = def.dt_s / def.substeps;
  m_half_size_m = 0.5 * def.robot_size_m;
  m_ball_decel_mps2 = def.ball_rolling_friction * def.gravity_mps2;
  m_max_wheel_step_mps = def.wheel_accel_limit_mps2 > 0.0 ? def.wheel_accel_limit_mps2 * m_sub_dt_s
                                                          : std::numeric_limits<double>::infinity();
  m_half_turn_per_mps = m_sub_dt_s / (2.0 * def.wheel_separation_m);
  m_robot = robot_state::at(0.5 * def.field_width_m, 0.5 * def.field_height_m, 0.0);
  m_ball = ball_state{0.75 * def.field_width_m, 0.5 * def.field_height_m, 0.0, 0.0};
}

void world::reset(const robot_state& robot, const ball_state& ball) noexcept {
  m_robot = robot;
  m_ball = ball;
}

step_events world::step(const command& c) noexcept {
  return step(
      to_wheel_speeds(c, m_def.wheel_separation_m, m_def.wheel_speed_limit_mps, m_def.dt_s));
}

step_events world::step(const wheel_speeds& target) noexcept {
  const double limit = m_def.wheel_speed_limit_mps;
  const double tl =
      std::isfinite(target.left_mps) ? std::clamp(target.left_mps, -limit, limit) : 0.0;
  const double tr =
      std::isfinite(target.right_mps) ? std::clamp(target.right_mps, -limit, limit) : 0.0;
  step_events ev;
  for (int i = 0; i < m_def.substeps; ++i) {
    m_robot.left_mps = approach(m_robot.left_mps, tl, m_max_wheel_step_mps);
    m_robot.right_mps = approach(m_robot.right_mps, tr, m_max_wheel_step_mps);
    integrate_robot_scaled(m_robot, m_sub_dt_s, m_half_turn_per_mps);
    if (const int w = collide_robot_walls(m_robot, m_half_size_m, m_field); w != 0) {
      if (!ev.wall_contact) ev.contact_wall = w;
      ev.wall_contact = true;
    }
    roll_ball(m_ball, m_ball_decel_mps2, m_def.ball_rest_speed_mps, m_sub_dt_s);
    if (collide_robot_ball(m_robot, m_half_size_m, m_def.wheel_separation_m, m_ball,
                           m_def.ball_radius_m, m_def.ball_robot_restitution))
      ev.ball_contact = true;
    if (const int w =
            collide_ball_walls(m_ball, m_def.ball_radius_m, m_def.ball_wall_restitution, m_field);
        w != 0) {
      ev.ball_wall_bounce = true;
      if (ev.goal == 0) ev.goal = m_field.goal_at(w, m_ball.y_m);
    }
  }
  return ev;
}

void world::sense(observation& out) const noexcept {
  gnp::sim::sense(m_field, m_half_size_m, m_def.wheel_separation_m, m_robot, m_ball, out);
}

}  // namespace gnp::sim

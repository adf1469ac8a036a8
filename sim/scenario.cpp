#include "sim/scenario.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/schema.hpp"
#include "sim/field.hpp"
#include "sim/geometry.hpp"
#include "sim/physics/collision.hpp"

namespace gnp::sim {

namespace {

gnp::param_spec required_number(std::string name, std::string doc) {
  gnp::param_spec p;
  p.name = std::move(name);
  p.type = gnp::param_type::number;
  p.doc = std::move(doc);
  p.required = true;
  return p;
}

gnp::param_spec required_object(std::string name, std::string doc) {
  gnp::param_spec p;
  p.name = std::move(name);
  p.type = gnp::param_type::object;
  p.doc = std::move(doc);
  p.required = true;
  return p;
}

const gnp::schema& robot_schema() {
  static const gnp::schema s = [] {
    gnp::schema out;
    out.add(required_number("x_m", "robot centre x, m"));
    out.add(required_number("y_m", "robot centre y, m"));
    out.number("heading_deg", 0.0, {}, {}, "heading, degrees, 0 along +x, counter-clockwise");
    return out;
  }();
  return s;
}

const gnp::schema& ball_schema() {
  static const gnp::schema s = [] {
    gnp::schema out;
    out.add(required_number("x_m", "ball centre x, m"));
    out.add(required_number("y_m", "ball centre y, m"));
    out.number("vx_mps", 0.0, {}, {}, "ball velocity x, m/s");
    out.number("vy_mps", 0.0, {}, {}, "ball velocity y, m/s");
    return out;
  }();
  return s;
}

const gnp::schema& start_schema() {
  static const gnp::schema s = [] {
    gnp::schema out;
    out.add(required_object("robot", "robot pose: x_m, y_m, heading_deg"));
    out.add(required_object("ball", "ball position and velocity: x_m, y_m, vx_mps, vy_mps"));
    return out;
  }();
  return s;
}

// A start written by hand may put a body exactly against a wall; rounding must not refuse it.
constexpr double tolerance_m = 1e-9;

}  // namespace

void validate_start(const start_state& s, const world_def& world, const std::string& path) {
  const std::string rp = join_path(path, "robot");
  const std::string bp = join_path(path, "ball");
  const robot_state& r = s.robot;
  const ball_state& b = s.ball;
  if (!std::isfinite(r.x_m)) throw input_error(join_path(rp, "x_m"), "must be finite");
  if (!std::isfinite(r.y_m)) throw input_error(join_path(rp, "y_m"), "must be finite");
  if (!std::isfinite(r.heading_rad))
    throw input_error(join_path(rp, "heading_deg"), "must be finite");
  if (!std::isfinite(b.x_m)) throw input_error(join_path(bp, "x_m"), "must be finite");
  if (!std::isfinite(b.y_m)) throw input_error(join_path(bp, "y_m"), "must be finite");
  if (!std::isfinite(b.vx_mps)) throw input_error(join_path(bp, "vx_mps"), "must be finite");
  if (!std::isfinite(b.vy_mps)) throw input_error(join_path(bp, "vy_mps"), "must be finite");
  const field f(world.field_width_m, world.field_height_m, world.corner_size_m, world.goal_width_m);
  const double half = 0.5 * world.robot_size_m;
  auto point = [](double x, double y) {
    std::ostringstream os;
    os << "(" << x << ", " << y << ")";
    return os.str();
  };
  auto crossing = [&](const char* what, const std::string& at, int wall_id) {
    std::ostringstream os;
    os << "the " << what << " at " << at << " crosses wall " << wall_id << " of the "
       << world.field_width_m << " x " << world.field_height_m << " m field";
    return os.str();
  };
  const std::string robot_at = point(r.x_m, r.y_m);
  const std::string ball_at = point(b.x_m, b.y_m);
  for (const wall& w : f) {
    if (w.distance(r.x_m, r.y_m) - square_extent(r, half, w.nx, w.ny) < -tolerance_m)
      throw input_error(rp, crossing("robot", robot_at, w.id));
    if (w.distance(b.x_m, b.y_m) - world.ball_radius_m < -tolerance_m)
      throw input_error(bp, crossing("ball", ball_at, w.id));
  }
  const square_contact q = closest_on_square(r, half, b.x_m, b.y_m);
  if (q.distance_m < world.ball_radius_m - tolerance_m)
    throw input_error(bp, std::string("the ball at ")
                              .append(ball_at)
                              .append(" overlaps the robot at ")
                              .append(robot_at));
}

start_state start_from_json(const nlohmann::json& j, const world_def& world,
                            const std::string& path) {
  const nlohmann::json top = start_schema().resolve(j, path);
  const nlohmann::json r = robot_schema().resolve(top.at("robot"), join_path(path, "robot"));
  const nlohmann::json b = ball_schema().resolve(top.at("ball"), join_path(path, "ball"));
  start_state s;
  s.robot = robot_state::at(r.at("x_m").get<double>(), r.at("y_m").get<double>(),
                            r.at("heading_deg").get<double>() * rad_per_deg);
  s.ball = ball_state{b.at("x_m").get<double>(), b.at("y_m").get<double>(),
                      b.at("vx_mps").get<double>(), b.at("vy_mps").get<double>()};
  validate_start(s, world, path);
  return s;
}

nlohmann::json to_json(const start_state& s) {
  return {{"robot",
           {{"x_m", s.robot.x_m},
            {"y_m", s.robot.y_m},
            {"heading_deg", s.robot.heading_rad * deg_per_rad}}},
          {"ball",
           {{"x_m", s.ball.x_m},
            {"y_m", s.ball.y_m},
            {"vx_mps", s.ball.vx_mps},
            {"vy_mps", s.ball.vy_mps}}}};
}

start_state load_start_file(const std::string& file, const world_def& world) {
  std::ifstream in(file);
  if (!in) throw input_error(file, "cannot open the start file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    // Not only syntax errors: a number no double holds (1e400) is an out_of_range error.
    throw input_error(file, "not valid JSON: " + json_error_text(e));
  }
  try {
    return start_from_json(j, world, "");
  } catch (const input_error& e) {
    throw input_error(file, e.what());
  }
}

}  // namespace gnp::sim

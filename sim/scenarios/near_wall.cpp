#include "sim/scenarios/near_wall.hpp"

#include <sstream>

#include "core/error.hpp"

namespace gnp::sim {

near_wall_scenario::near_wall_scenario(const world_def& world, int wall_id, double max_distance_m,
                                       double margin_m, double robot_margin_m,
                                       double min_separation_m)
    : m_robot_place(world, robot_margin_m, min_separation_m),
      m_ball_place(world, margin_m, min_separation_m),
      m_wall_id(wall_id),
      m_near_m(world.ball_radius_m),
      m_far_m(max_distance_m) {
  if (max_distance_m < world.ball_radius_m) {
    std::ostringstream os;
    os << "must be >= the ball radius (" << world.ball_radius_m << " m), got " << max_distance_m;
    throw input_error("max_distance_m", os.str());
  }
}

ball_state near_wall_scenario::respawn(gnp::rng& r, const robot_state& robot) const {
  int wall_id = m_wall_id;
  if (wall_id == 0) {
    // A wall drawn in proportion to its length: the band is uniform along the whole boundary.
    const double w = m_ball_place.world().field_width_m;
    const double h = m_ball_place.world().field_height_m;
    const double u = r.uniform(0.0, 2.0 * (w + h));
    wall_id = u < w ? 1 : u < w + h ? 2 : u < 2.0 * w + h ? 3 : 4;
  }
  return m_ball_place.ball_near_wall(r, robot, wall_id, m_near_m, m_far_m);
}

start_state near_wall_scenario::start(std::uint64_t seed, std::uint64_t episode_index) const {
  gnp::rng r = gnp::rng::stream(seed, {episode_index, gnp::tag("scenario")});
  start_state s;
  s.robot = m_robot_place.robot(r);
  s.ball = respawn(r, s.robot);
  return s;
}

namespace {

gnp::schema band_schema(double max_distance_m) {
  return gnp::schema()
      .number("max_distance_m", max_distance_m, 0.0, {},
              "largest distance from the ball centre to the wall line, m")
      .number("margin_m", 0.05, 0.0, {}, "least gap between the ball and the other walls, m")
      .number("robot_margin_m", 0.15, 0.0, {}, "least gap between the robot and a wall, m")
      .number("min_separation_m", 0.3, 0.0, {}, "least robot-ball centre distance, m");
}

scenario_ptr make(const nlohmann::json& p, const world_def& w, int wall_id) {
  return std::make_unique<near_wall_scenario>(
      w, wall_id, p.at("max_distance_m").get<double>(), p.at("margin_m").get<double>(),
      p.at("robot_margin_m").get<double>(), p.at("min_separation_m").get<double>());
}

[[maybe_unused]] const bool near_wall_scenario_registered = [] {
  scenario_registry().add(
      {"near-wall", "ball in a band along one of the four walls (wall-avoidance training)",
       band_schema(0.12),
       [](const nlohmann::json& p, const world_def& w) { return make(p, w, 0); }});
  for (int k = 1; k <= 4; ++k) {
    scenario_registry().add({"close-to-wall-" + std::to_string(k),
                             "ball within 5 cm of wall " + std::to_string(k) +
                                 (k == 1   ? " (bottom, y = 0)"
                                  : k == 2 ? " (right, x = W)"
                                  : k == 3 ? " (top, y = H)"
                                           : " (left, x = 0)"),
                             band_schema(0.05), [k](const nlohmann::json& p, const world_def& w) {
                               return make(p, w, k);
                             }});
  }
  return true;
}();

}  // namespace

}  // namespace gnp::sim

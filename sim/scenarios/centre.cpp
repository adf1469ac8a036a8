#include "sim/scenarios/centre.hpp"

namespace gnp::sim {

start_state centre_scenario::start(std::uint64_t seed, std::uint64_t episode_index) const {
  gnp::rng r = gnp::rng::stream(seed, {episode_index, gnp::tag("scenario")});
  const world_def& w = m_place.world();
  start_state s;
  s.ball = ball_state{0.5 * w.field_width_m, 0.5 * w.field_height_m, 0.0, 0.0};
  const double sep2 = m_place.min_separation_m() * m_place.min_separation_m();
  double best_d2 = -1.0;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const robot_state robot = m_place.robot(r);
    const double dx = robot.x_m - s.ball.x_m;
    const double dy = robot.y_m - s.ball.y_m;
    const double d2 = dx * dx + dy * dy;
    if (d2 > best_d2) {
      best_d2 = d2;
      s.robot = robot;
    }
    if (d2 >= sep2) break;
  }
  return s;
}

namespace {
[[maybe_unused]] const bool centre_scenario_registered = [] {
  scenario_registry().add(
      {"centre", "ball at the centre of the field, robot at a uniform place and heading",
       gnp::schema()
           .number("margin_m", 0.05, 0.0, {}, "least gap between a wall and the robot, m")
           .number("min_separation_m", 0.3, 0.0, {}, "least robot-ball centre distance, m"),
       [](const nlohmann::json& p, const world_def& w) -> scenario_ptr {
         return std::make_unique<centre_scenario>(w, p.at("margin_m").get<double>(),
                                                  p.at("min_separation_m").get<double>());
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::sim

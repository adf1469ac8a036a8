#include "sim/scenarios/random.hpp"

namespace gnp::sim {

start_state random_scenario::start(std::uint64_t seed, std::uint64_t episode_index) const {
  gnp::rng r = gnp::rng::stream(seed, {episode_index, gnp::tag("scenario")});
  start_state s;
  s.robot = m_place.robot(r);
  s.ball = m_place.ball(r, s.robot);
  return s;
}

namespace {
[[maybe_unused]] const bool random_scenario_registered = [] {
  scenario_registry().add(
      {"random", "robot and ball at uniform places with margins and a minimum separation",
       gnp::schema()
           .number("margin_m", 0.05, 0.0, {}, "least gap between a wall and robot or ball, m")
           .number("min_separation_m", 0.3, 0.0, {}, "least robot-ball centre distance, m"),
       [](const nlohmann::json& p, const world_def& w) -> scenario_ptr {
         return std::make_unique<random_scenario>(w, p.at("margin_m").get<double>(),
                                                  p.at("min_separation_m").get<double>());
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::sim

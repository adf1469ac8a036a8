#include "time_near_ball.hpp"

#include <limits>

namespace example {

void time_near_ball::begin() {
  m_steps = 0;
  m_near_steps = 0;
  m_near_s = 0.0;
}

void time_near_ball::observe(const gnp::sim::observation& before, const gnp::sim::command&,
                             const gnp::sim::observation& after) noexcept {
  ++m_steps;
  if (after.ball_distance_m < m_radius_m) {
    ++m_near_steps;
    m_near_s += after.time_s - before.time_s;
  }
}

gnp::fitness::episode_score time_near_ball::finish() {
  if (m_steps == 0) return {0.0, {std::numeric_limits<double>::quiet_NaN(), 0.0}};
  const double fraction = static_cast<double>(m_near_steps) / static_cast<double>(m_steps);
  return {fraction, {fraction, m_near_s}};
}

namespace {
// Runs when the program loads: the id is then known to configs, `gnp list` and the registry.
[[maybe_unused]] const bool time_near_ball_registered = [] {
  gnp::fitness::fitness_function_registry().add(
      {"time-near-ball", "fraction of the steps with the ball within radius_m of the robot",
       gnp::schema().number("radius_m", 0.15, 1e-9, std::nullopt,
                            "robot centre to ball centre under which the ball is near, m"),
       [](const nlohmann::json& p) -> gnp::fitness::fitness_function_ptr {
         return std::make_unique<time_near_ball>(p.at("radius_m").get<double>());
       }});
  return true;
}();
}  // namespace

}  // namespace example

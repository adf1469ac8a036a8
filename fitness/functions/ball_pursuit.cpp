#include "fitness/functions/ball_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gnp::fitness {

void ball_pursuit::begin() {
  m_steps = 0;
  m_reached = 0;
  m_abs_angle_sum_deg = 0.0;
  m_time_to_reach_sum_s = 0.0;
  m_spawn_time_s = 0.0;
}

void ball_pursuit::observe(const sim::observation&, const sim::command&,
                           const sim::observation& after) noexcept {
  ++m_steps;
  m_abs_angle_sum_deg += std::abs(after.ball_angle_deg);
  if (after.events.ball_reached) {
    ++m_reached;
    m_time_to_reach_sum_s += after.time_s - m_spawn_time_s;
    m_spawn_time_s = after.time_s;
  }
}

episode_score ball_pursuit::finish() {
  const double mean_angle =
      m_steps > 0 ? m_abs_angle_sum_deg / static_cast<double>(m_steps) : 180.0;
  const double mean_time = m_reached > 0 ? m_time_to_reach_sum_s / static_cast<double>(m_reached)
                                         : std::numeric_limits<double>::quiet_NaN();
  double score =
      m_w.balls * static_cast<double>(m_reached) + m_w.angle * (1.0 - mean_angle / 180.0);
  if (m_reached > 0) score += m_w.time * std::max(0.0, 1.0 - mean_time / m_w.time_scale_s);
  return {score, {static_cast<double>(m_reached), mean_time, mean_angle}};
}

namespace {
[[maybe_unused]] const bool ball_pursuit_registered = [] {
  const ball_pursuit_weights d;
  fitness_function_registry().add(
      {"ball-pursuit", "balls reached, time to reach and mean |angle to ball|",
       schema()
           .number("w_balls", d.balls, 0.0, std::nullopt, "weight per ball reached")
           .number("w_angle", d.angle, 0.0, std::nullopt, "weight of 1 - mean |angle| / 180")
           .number("w_time", d.time, 0.0, std::nullopt,
                   "weight of 1 - mean time to reach / time_scale_s")
           .number("time_scale_s", d.time_scale_s, 1e-9, std::nullopt,
                   "time to reach that scores 0, s"),
       [](const nlohmann::json& p) -> fitness_function_ptr {
         return std::make_unique<ball_pursuit>(ball_pursuit_weights{
             p.at("w_balls").get<double>(), p.at("w_angle").get<double>(),
             p.at("w_time").get<double>(), p.at("time_scale_s").get<double>()});
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::fitness

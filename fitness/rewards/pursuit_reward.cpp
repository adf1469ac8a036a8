#include "fitness/rewards/pursuit_reward.hpp"

#include <cmath>

namespace gnp::fitness {

double pursuit_reward::reward(const sim::observation& before, const sim::command&,
                              const sim::observation& after) {
  double r = 0.0;
  if (after.events.ball_reached) r += m_w.reach;
  if (after.events.wall_contact) r -= m_w.wall;
  if (!after.events.ball_respawned) {
    r += m_w.angle * (std::abs(before.ball_angle_deg) - std::abs(after.ball_angle_deg)) / 180.0;
    r += m_w.distance * (before.ball_distance_m - after.ball_distance_m);
  }
  return r;
}

namespace {
[[maybe_unused]] const bool pursuit_reward_registered = [] {
  const pursuit_reward_weights d;
  reward_registry().add(
      {"pursuit_reward", "reach bonus plus progress in angle and distance to the ball",
       schema()
           .number("reach_reward", d.reach, std::nullopt, std::nullopt, "reward for a reach")
           .number("angle_weight", d.angle, std::nullopt, std::nullopt,
                   "weight of the decrease of |angle to ball| / 180")
           .number("distance_weight", d.distance, std::nullopt, std::nullopt,
                   "weight of the decrease of the distance to the ball, per m")
           .number("wall_penalty", d.wall, std::nullopt, std::nullopt,
                   "subtracted on a step with a wall contact"),
       [](const nlohmann::json& p) -> step_reward_ptr {
         return std::make_unique<pursuit_reward>(pursuit_reward_weights{
             p.at("reach_reward").get<double>(), p.at("angle_weight").get<double>(),
             p.at("distance_weight").get<double>(), p.at("wall_penalty").get<double>()});
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::fitness

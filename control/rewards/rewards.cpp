#include "control/reward.hpp"
#include "control/rewards/pursuit.hpp"
#include "control/rewards/pursuit_avoid.hpp"
#include "control/rewards/pursuit_progress.hpp"
#include "control/rewards/wall_avoidance.hpp"

namespace gnp::control {
namespace {

gnp::schema& pursuit_params(gnp::schema& s, double progress_weight, double reach_bonus) {
  return s
      .number("angle_scale_deg", 90.0, 1e-9, {},
              "ball angle at which the facing reward is 0, degrees")
      .number("progress_weight", progress_weight, {}, {},
              "reward per m/s of closing speed towards the ball")
      .number("reach_bonus", reach_bonus, {}, {}, "reward of a step that reaches the ball");
}
gnp::schema& penalty_params(gnp::schema& s, double safe_m) {
  return s.number("proximity_weight", 1.0, 0.0, {}, "weight of the wall proximity penalty")
      .number("safe_m", safe_m, 1e-9, {}, "body-to-wall clearance below which the penalty grows, m")
      .number("contact_penalty", 1.0, 0.0, {}, "penalty of a step touching a wall");
}
double num(const nlohmann::json& p, const char* key) {
  return p.at(key).get<double>();
}

pursuit_reward make_pursuit(const nlohmann::json& p) {
  return {num(p, "angle_scale_deg"), num(p, "progress_weight"), num(p, "reach_bonus")};
}

[[maybe_unused]] const bool rewards_registered = [] {
  gnp::schema pursuit;
  pursuit_params(pursuit, 0.0, 1.0);
  reward_registry().add({"pursuit", "1 - |ball angle| / scale, a bonus on reaching the ball",
                         pursuit, [](const nlohmann::json& p) -> reward_ptr {
                           return std::make_unique<pursuit_reward>(make_pursuit(p));
                         }});

  gnp::schema wall;
  wall.number("forward_weight", 0.2, 0.0, {}, "reward per m/s of forward speed");
  penalty_params(wall, 0.15);
  reward_registry().add({"wall-avoidance",
                         "forward speed, minus penalties for wall proximity and contact", wall,
                         [](const nlohmann::json& p) -> reward_ptr {
                           return std::make_unique<wall_avoidance_reward>(
                               num(p, "forward_weight"), num(p, "proximity_weight"),
                               num(p, "safe_m"), num(p, "contact_penalty"));
                         }});

  gnp::schema both;
  both.number("pursuit_weight", 1.0, 0.0, {}, "weight of the pursuit reward")
      .number("avoid_weight", 1.0, 0.0, {}, "weight of the wall penalties");
  pursuit_params(both, 0.0, 3.0);
  penalty_params(both, 0.10);
  reward_registry().add({"pursuit-avoid",
                         "pursuit reward plus weighted wall proximity and contact penalties", both,
                         [](const nlohmann::json& p) -> reward_ptr {
                           return std::make_unique<pursuit_avoid_reward>(
                               num(p, "pursuit_weight"), num(p, "avoid_weight"), make_pursuit(p),
                               wall_avoidance_reward(0.0, num(p, "proximity_weight"),
                                                     num(p, "safe_m"), num(p, "contact_penalty")));
                         }});

  const pursuit_progress_weights d;
  reward_registry().add(
      {"pursuit-progress", "reach bonus plus progress in angle and distance to the ball (GNP-RL)",
       gnp::schema()
           .number("reach_reward", d.reach, {}, {}, "reward for a reach")
           .number("angle_weight", d.angle, {}, {},
                   "weight of the decrease of |angle to ball| / 180")
           .number("distance_weight", d.distance, {}, {},
                   "weight of the decrease of the distance to the ball, per m")
           .number("wall_penalty", d.wall, {}, {}, "subtracted on a step with a wall contact"),
       [](const nlohmann::json& p) -> reward_ptr {
         return std::make_unique<pursuit_progress_reward>(
             pursuit_progress_weights{num(p, "reach_reward"), num(p, "angle_weight"),
                                      num(p, "distance_weight"), num(p, "wall_penalty")});
       }});
  // The id GNP-RL's reward had in a registry of its own, before the rewards became one registry
  // with one id style.
  reward_registry().retire("pursuit_reward", "pursuit-progress");
  return true;
}();

}  // namespace
}  // namespace gnp::control

#include "sim/controllers/pursue.hpp"

namespace gnp::sim {
namespace {
[[maybe_unused]] const bool pursue_controller_registered = [] {
  controller_registry().add(
      {"pursue", "proportional steering towards the ball",
       gnp::schema()
           .number("speed_mps", 0.6, 0.0, {}, "forward speed with the ball straight ahead, m/s")
           .number("gain", 0.3, 0.0, {}, "steering per step as a fraction of the ball angle")
           .number("max_steer_deg", 20.0, 0.0, 180.0, "largest heading change per step, degrees")
           .number("slow_angle_deg", 90.0, 1.0, 180.0,
                   "ball angle at which the forward speed falls to 0, degrees"),
       [](const nlohmann::json& p) -> controller_ptr {
         return std::make_unique<pursue_controller>(
             p.at("speed_mps").get<double>(), p.at("gain").get<double>(),
             p.at("max_steer_deg").get<double>(), p.at("slow_angle_deg").get<double>());
       }});
  return true;
}();
}  // namespace
}  // namespace gnp::sim

#include "sim/controllers/random.hpp"

namespace gnp::sim {

void random_controller::reset(const episode_context& ctx) {
  m_rng = gnp::rng::stream(ctx.seed, {ctx.episode_index, gnp::tag("controller")});
  m_left_in_hold = 0;
  m_current = command::stop();
}

command random_controller::act(const observation&) {
  if (m_left_in_hold == 0) {
    const double left = m_rng.uniform(-m_max_speed_mps, m_max_speed_mps);
    const double right = m_rng.uniform(-m_max_speed_mps, m_max_speed_mps);
    m_current = command::wheels(left, right);
    m_left_in_hold = m_hold_steps;
  }
  --m_left_in_hold;
  return m_current;
}

namespace {
[[maybe_unused]] const bool random_controller_registered = [] {
  controller_registry().add(
      {"random", "seeded random wheel speeds, held for a few steps",
       gnp::schema()
           .integer("hold_steps", 6, 1, 1000000, "control steps each random command is held")
           .number("max_speed_mps", 1.0, 0.0, {}, "largest |wheel speed| drawn, m/s"),
       [](const nlohmann::json& p) -> controller_ptr {
         return std::make_unique<random_controller>(
             static_cast<std::uint64_t>(p.at("hold_steps").get<long long>()),
             p.at("max_speed_mps").get<double>());
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::sim

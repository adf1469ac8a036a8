#include "fitness/functions/wall_avoidance.hpp"

#include <limits>

namespace gnp::fitness {

void wall_avoidance::begin() {
  m_steps = 0;
  m_close_steps = 0;
  m_contact_steps = 0;
  m_contacts = 0;
  m_in_contact = false;
}

void wall_avoidance::observe(const sim::observation&, const sim::command&,
                             const sim::observation& after) noexcept {
  ++m_steps;
  if (after.wall_clearance_m < m_p.close_m) ++m_close_steps;
  const bool contact = after.events.wall_contact;
  if (contact) {
    ++m_contact_steps;
    if (!m_in_contact) ++m_contacts;
  }
  m_in_contact = contact;
}

episode_score wall_avoidance::finish() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(m_steps);
  const double f_close = m_steps > 0 ? static_cast<double>(m_close_steps) / n : nan;
  const double f_contact = m_steps > 0 ? static_cast<double>(m_contact_steps) / n : nan;
  const double weights = m_p.close_weight + m_p.contact_weight;
  double kept = 1.0;
  if (m_steps > 0 && weights > 0.0)
    kept -= (m_p.close_weight * f_close + m_p.contact_weight * f_contact) / weights;
  const double score = kept / (1.0 + m_p.contact_penalty * static_cast<double>(m_contacts));
  return {score, {static_cast<double>(m_contacts), f_contact, f_close}};
}

namespace {
[[maybe_unused]] const bool wall_avoidance_registered = [] {
  const wall_avoidance_params d;
  fitness_function_registry().add(
      {"wall-avoidance", "1 for keeping clear of the walls, lowered by contacts and time close",
       schema()
           .number("close_m", d.close_m, 1e-9, std::nullopt,
                   "robot body closer than this to a wall counts as close, m")
           .number("close_weight", d.close_weight, 0.0, std::nullopt,
                   "weight of the fraction of steps close to a wall")
           .number("contact_weight", d.contact_weight, 0.0, std::nullopt,
                   "weight of the fraction of steps touching a wall")
           .number("contact_penalty", d.contact_penalty, 0.0, std::nullopt,
                   "score divided by 1 + contact_penalty * contact onsets"),
       [](const nlohmann::json& p) -> fitness_function_ptr {
         return std::make_unique<wall_avoidance>(wall_avoidance_params{
             p.at("close_m").get<double>(), p.at("close_weight").get<double>(),
             p.at("contact_weight").get<double>(), p.at("contact_penalty").get<double>()});
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::fitness

#include "fitness/functions/speed_control.hpp"

#include <limits>

namespace gnp::fitness {

namespace {

// Counts a change of sign of `x` outside the dead band [-band, band]; inside it the previous
// sign is kept, so slowing through zero and back is one change, not noise.
void track_sign(double x, double band, int& sign, std::uint64_t& changes) noexcept {
  if (x <= band && x >= -band) return;
  const int s = x > 0.0 ? 1 : -1;
  if (sign != 0 && s != sign) ++changes;
  sign = s;
}

}  // namespace

void speed_control::begin() {
  m_steps = 0;
  m_stopped = 0;
  m_reversing = 0;
  m_sign_changes = 0;
  m_credit_sum = 0.0;
  m_speed_sum_mps = 0.0;
  m_elapsed_s = 0.0;
  m_speed_sign = 0;
  m_turn_sign = 0;
}

void speed_control::observe(const sim::observation& before, const sim::command&,
                            const sim::observation& after) noexcept {
  ++m_steps;
  const double v = after.speed_mps;
  m_speed_sum_mps += v;
  if (v > m_p.stop_mps) {
    const double credit = v / m_p.target_mps;
    m_credit_sum += credit > 1.0 ? 1.0 : credit;
  }
  if (v <= m_p.stop_mps && v >= -m_p.stop_mps) ++m_stopped;
  if (v < -m_p.stop_mps) ++m_reversing;
  track_sign(v, m_p.stop_mps, m_speed_sign, m_sign_changes);
  track_sign(after.turn_rate_dps, m_p.turn_deadband_dps, m_turn_sign, m_sign_changes);
  const double dt = after.time_s - before.time_s;
  if (dt > 0.0) m_elapsed_s += dt;
}

episode_score speed_control::finish() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (m_steps == 0) return {0.0, {nan, nan, nan, nan}};
  const double n = static_cast<double>(m_steps);
  const double c = m_credit_sum / n;
  const double f_rev = static_cast<double>(m_reversing) / n;
  const double d = m_elapsed_s > 0.0 ? static_cast<double>(m_sign_changes) / m_elapsed_s : 0.0;
  const double score = c * (1.0 - m_p.reverse_weight * f_rev) / (1.0 + m_p.dither_weight * d);
  return {score, {m_speed_sum_mps / n, static_cast<double>(m_stopped) / n, f_rev, d}};
}

namespace {
[[maybe_unused]] const bool speed_control_registered = [] {
  const speed_control_params d;
  fitness_function_registry().add(
      {"speed-control",
       "holding a useful forward speed; stopping, reversing and dithering are penalised",
       schema()
           .number("target_mps", d.target_mps, 1e-9, std::nullopt,
                   "forward speed that earns full credit, m/s")
           .number("stop_mps", d.stop_mps, 0.0, std::nullopt,
                   "|speed| at or under this counts as stopped (and has no sign), m/s")
           .number("turn_deadband_dps", d.turn_deadband_dps, 0.0, std::nullopt,
                   "|turn rate| at or under this has no sign, deg/s")
           .number("reverse_weight", d.reverse_weight, 0.0, 1.0,
                   "score multiplied by 1 - reverse_weight * fraction of steps reversing")
           .number("dither_weight", d.dither_weight, 0.0, std::nullopt,
                   "score divided by 1 + dither_weight * sign changes per second"),
       [](const nlohmann::json& p) -> fitness_function_ptr {
         return std::make_unique<speed_control>(speed_control_params{
             p.at("target_mps").get<double>(), p.at("stop_mps").get<double>(),
             p.at("turn_deadband_dps").get<double>(), p.at("reverse_weight").get<double>(),
             p.at("dither_weight").get<double>()});
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::fitness

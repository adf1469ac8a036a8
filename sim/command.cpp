#include "sim/command.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gnp::sim {

namespace {
double finite_or_zero(double x) noexcept {
  return std::isfinite(x) ? x : 0.0;
}
}  // namespace

wheel_speeds to_wheel_speeds(const command& c, double wheel_separation_m,
                             double wheel_speed_limit_mps, double dt_s) noexcept {
  return wheel_converter(wheel_separation_m, wheel_speed_limit_mps, dt_s)(c);
}

wheel_converter::wheel_converter(double wheel_separation_m, double wheel_speed_limit_mps,
                                 double dt_s) noexcept
    : m_limit_mps(wheel_speed_limit_mps),
      m_half_diff_per_deg(0.5 * wheel_separation_m * (std::numbers::pi / 180.0) / dt_s) {}

wheel_speeds wheel_converter::operator()(const command& c) const noexcept {
  const double limit = m_limit_mps;
  if (c.mode == command_mode::wheels)
    return {std::clamp(finite_or_zero(c.left_mps), -limit, limit),
            std::clamp(finite_or_zero(c.right_mps), -limit, limit)};
  // Half the wheel speed difference; saturating it first gives the turn priority over the speed.
  const double half_diff =
      std::clamp(finite_or_zero(c.steer_deg) * m_half_diff_per_deg, -limit, limit);
  const double speed_room = limit - std::abs(half_diff);
  const double v = std::clamp(finite_or_zero(c.speed_mps), -speed_room, speed_room);
  return {v - half_diff, v + half_diff};
}

}  // namespace gnp::sim

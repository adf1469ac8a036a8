#pragma once
// Small geometric helpers shared by the simulator: angle units and wrapping.
//
// Angles inside the simulator are radians; the API edge (observations, start files, traces)
// uses degrees. Wrapped angles lie in (-180, 180] degrees or (-pi, pi] radians.

#include <cmath>
#include <numbers>

namespace gnp::sim {

inline constexpr double pi = std::numbers::pi;
inline constexpr double deg_per_rad = 180.0 / std::numbers::pi;
inline constexpr double rad_per_deg = std::numbers::pi / 180.0;

/// `a` wrapped into (-180, 180] degrees; any finite input.
inline double wrap_deg(double a) noexcept {
  if (a > 180.0 || a <= -180.0) {
    a = std::remainder(a, 360.0);
    if (a <= -180.0) a += 360.0;
  }
  return a;
}

/// `a` wrapped into (-pi, pi] radians; any finite input.
inline double wrap_rad(double a) noexcept {
  if (a > pi || a <= -pi) {
    a = std::remainder(a, 2.0 * pi);
    if (a <= -pi) a += 2.0 * pi;
  }
  return a;
}

/// sin(h) / h and sin(h), computed without dividing by a small h.
struct sinc_pair {
  double sinc;
  double sin;
  double cos;
};

/// sin(h)/h, sin(h) and cos(h). For |h| <= 0.25 (every control step of a robot at the default
/// limits) Taylor polynomials are used, whose truncation errors (below 1e-17) are far below one
/// ulp; they are evaluated in Estrin's scheme, which shortens the chain of dependent operations.
/// Larger angles use the library functions.
inline sinc_pair sinc_sin_cos(double h) noexcept {
  if (std::abs(h) <= 0.25) {
    const double h2 = h * h;
    const double h4 = h2 * h2;
    const double s0 = 1.0 - h2 * (1.0 / 6.0);
    const double s1 = 1.0 / 120.0 - h2 * (1.0 / 5040.0);
    const double s2 = 1.0 / 362880.0 - h2 * (1.0 / 39916800.0);
    const double sinc = s0 + h4 * (s1 + h4 * s2);
    const double c0 = 1.0 - h2 * 0.5;
    const double c1 = 1.0 / 24.0 - h2 * (1.0 / 720.0);
    const double c2 = 1.0 / 40320.0 - h2 * (1.0 / 3628800.0);
    const double c3 = 1.0 / 479001600.0;
    const double cos = c0 + h4 * (c1 + h4 * (c2 + h4 * c3));
    return {sinc, h * sinc, cos};
  }
  const double s = std::sin(h);
  return {s / h, s, std::cos(h)};
}

}  // namespace gnp::sim

#include "sim/command.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/controller.hpp"

namespace gnp::sim {
namespace {

constexpr double sep = 0.075;
constexpr double lim = 1.0;
constexpr double dt = 1.0 / 60.0;

TEST(Command, WheelsAreClampedEachOnItsOwn) {
  EXPECT_EQ(to_wheel_speeds(command::wheels(0.3, -0.4), sep, lim, dt), (wheel_speeds{0.3, -0.4}));
  EXPECT_EQ(to_wheel_speeds(command::wheels(2.0, -3.0), sep, lim, dt), (wheel_speeds{1.0, -1.0}));
}

TEST(Command, SteerGivesTheHeadingChangeOverTheStep) {
  const wheel_speeds w = to_wheel_speeds(command::steer(0.2, 3.0), sep, lim, dt);
  const double turn_rad = (w.right_mps - w.left_mps) / sep * dt;
  EXPECT_NEAR(turn_rad * 180.0 / std::numbers::pi, 3.0, 1e-12);
  EXPECT_NEAR(0.5 * (w.left_mps + w.right_mps), 0.2, 1e-12);
}

TEST(Command, TurnHasPriorityOverSpeed) {
  // 5 degrees in 1/60 s needs a half difference of about 0.196 m/s; full speed must give way.
  const wheel_speeds w = to_wheel_speeds(command::steer(1.0, 5.0), sep, lim, dt);
  EXPECT_DOUBLE_EQ(w.right_mps, 1.0);
  const double turn_rad = (w.right_mps - w.left_mps) / sep * dt;
  EXPECT_NEAR(turn_rad * 180.0 / std::numbers::pi, 5.0, 1e-12);
  // A turn beyond what the wheels can do becomes a spin at the limit.
  const wheel_speeds spin = to_wheel_speeds(command::steer(0.5, -90.0), sep, lim, dt);
  EXPECT_EQ(spin, (wheel_speeds{1.0, -1.0}));
}

TEST(Command, NonFiniteInputsCountAsZero) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(to_wheel_speeds(command::wheels(nan, 0.5), sep, lim, dt), (wheel_speeds{0.0, 0.5}));
  EXPECT_EQ(to_wheel_speeds(command::steer(nan, nan), sep, lim, dt), (wheel_speeds{0.0, 0.0}));
}

}  // namespace
}  // namespace gnp::sim

#include "sim/robot.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/world.hpp"
#include "test_util.hpp"

namespace gnp::sim {
namespace {

world make_world(int substeps = 1, double accel = 0.0) {
  world_def def;
  def.substeps = substeps;
  def.wheel_accel_limit_mps2 = accel;
  return world(def);
}

TEST(Robot, StraightDrivingCoversSpeedTimesTime) {
  world w = make_world();
  w.reset(robot_state::at(0.3, 0.4, 0.0), testing::parked_ball());
  for (int i = 0; i < 60; ++i)
    w.step(wheel_speeds{0.5, 0.5});
  EXPECT_NEAR(w.robot().x_m, 0.3 + 0.5 * 1.0, 1e-12);
  EXPECT_NEAR(w.robot().y_m, 0.4, 1e-15);
  // Diagonally too.
  w.reset(robot_state::at(0.3, 0.3, pi / 4.0), testing::parked_ball());
  for (int i = 0; i < 30; ++i)
    w.step(wheel_speeds{0.8, 0.8});
  const double d = 0.8 * 0.5 / std::sqrt(2.0);
  EXPECT_NEAR(w.robot().x_m, 0.3 + d, 1e-12);
  EXPECT_NEAR(w.robot().y_m, 0.3 + d, 1e-12);
}

TEST(Robot, SpinningInPlaceKeepsTheCentre) {
  world w = make_world();
  w.reset(robot_state::at(0.75, 0.65, 0.3), testing::parked_ball());
  const double omega = 2.0 * 0.4 / 0.075;  // rad/s for wheels -0.4, +0.4
  for (int i = 0; i < 150; ++i)
    w.step(wheel_speeds{-0.4, 0.4});
  EXPECT_NEAR(w.robot().x_m, 0.75, 1e-14);
  EXPECT_NEAR(w.robot().y_m, 0.65, 1e-14);
  EXPECT_NEAR(w.robot().heading_rad, wrap_rad(0.3 + omega * 150.0 / 60.0), 1e-10);
  EXPECT_NEAR(w.robot().heading_cos, std::cos(w.robot().heading_rad), 1e-12);
  EXPECT_NEAR(w.robot().heading_sin, std::sin(w.robot().heading_rad), 1e-12);
  EXPECT_GT(w.robot().heading_rad, -pi);
  EXPECT_LE(w.robot().heading_rad, pi);
}

TEST(Robot, ArcRadiusIsSpeedOverTurnRate) {
  world w = make_world();
  const double left = 0.3;
  const double right = 0.5;
  const double v = 0.5 * (left + right);
  const double omega = (right - left) / 0.075;
  const double radius = v / omega;  // 0.15 m
  w.reset(robot_state::at(0.75, 0.5, 0.0), testing::parked_ball());
  // Heading 0 and turning left: the centre of the circle is straight to the left.
  const double cx = 0.75;
  const double cy = 0.5 + radius;
  for (int i = 0; i < 200; ++i) {
    w.step(wheel_speeds{left, right});
    EXPECT_NEAR(std::hypot(w.robot().x_m - cx, w.robot().y_m - cy), radius, 1e-12);
  }
  // And the heading after t seconds is omega * t.
  EXPECT_NEAR(w.robot().heading_rad, wrap_rad(omega * 200.0 / 60.0), 1e-10);
}

TEST(Robot, IntegrationIsExactWhateverTheSubsteps) {
  world one = make_world(1);
  world many = make_world(16);
  for (world* w : {&one, &many})
    w->reset(robot_state::at(0.5, 0.5, 1.0), testing::parked_ball());
  for (int i = 0; i < 40; ++i) {
    const wheel_speeds cmd{0.1 + 0.01 * i, 0.45 - 0.012 * i};
    one.step(cmd);
    many.step(cmd);
  }
  EXPECT_NEAR(one.robot().x_m, many.robot().x_m, 1e-12);
  EXPECT_NEAR(one.robot().y_m, many.robot().y_m, 1e-12);
  EXPECT_NEAR(one.robot().heading_rad, many.robot().heading_rad, 1e-12);
}

TEST(Robot, NearlyStraightArcsHaveNoSingularity) {
  robot_state r = robot_state::at(0.0, 0.0, 0.0);
  r.left_mps = 0.5;
  r.right_mps = 0.5 + 1e-13;
  integrate_robot(r, 0.075, 1.0);
  EXPECT_TRUE(std::isfinite(r.x_m));
  EXPECT_NEAR(r.x_m, 0.5, 1e-12);
  EXPECT_NEAR(r.y_m, 0.0, 1e-12);
}

TEST(Robot, WheelAccelerationLimit) {
  world w = make_world(4, 6.0);
  w.reset(robot_state::at(0.5, 0.5, 0.0), testing::parked_ball());
  w.step(wheel_speeds{1.0, -1.0});
  EXPECT_NEAR(w.robot().left_mps, 6.0 / 60.0, 1e-15);
  EXPECT_NEAR(w.robot().right_mps, -6.0 / 60.0, 1e-15);
  for (int i = 0; i < 20; ++i)
    w.step(wheel_speeds{1.0, -1.0});
  EXPECT_EQ(w.robot().left_mps, 1.0);
  EXPECT_EQ(w.robot().right_mps, -1.0);
  // Without a limit the wheels take the target at once, clamped to the speed limit.
  world free = make_world();
  free.step(wheel_speeds{3.0, -0.2});
  EXPECT_EQ(free.robot().left_mps, 1.0);
  EXPECT_EQ(free.robot().right_mps, -0.2);
}

TEST(Robot, SquareExtentAlongANormal) {
  const robot_state axis = robot_state::at(0.0, 0.0, 0.0);
  EXPECT_NEAR(square_extent(axis, 0.0375, 0.0, 1.0), 0.0375, 1e-15);
  const robot_state diag = robot_state::at(0.0, 0.0, pi / 4.0);
  EXPECT_NEAR(square_extent(diag, 0.0375, 0.0, 1.0), 0.0375 * std::sqrt(2.0), 1e-15);
}

}  // namespace
}  // namespace gnp::sim

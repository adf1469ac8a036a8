#include "sim/controllers/pursue.hpp"

#include <gtest/gtest.h>

namespace gnp::sim {
namespace {

observation ball_at(double angle_deg) {
  observation o;
  o.ball_angle_deg = angle_deg;
  return o;
}

TEST(PursueController, SteersTowardsTheBall) {
  pursue_controller c(0.6, 0.3, 20.0, 90.0);
  const command ahead = c.act(ball_at(0.0));
  EXPECT_EQ(ahead.mode, command_mode::steer);
  EXPECT_EQ(ahead.speed_mps, 0.6);
  EXPECT_EQ(ahead.steer_deg, 0.0);
  const command left = c.act(ball_at(30.0));
  EXPECT_NEAR(left.steer_deg, 9.0, 1e-12);
  EXPECT_NEAR(left.speed_mps, 0.4, 1e-12);
  const command right = c.act(ball_at(-30.0));
  EXPECT_NEAR(right.steer_deg, -9.0, 1e-12);
  // Behind: the largest turn, in place.
  const command behind = c.act(ball_at(180.0));
  EXPECT_EQ(behind.steer_deg, 20.0);
  EXPECT_EQ(behind.speed_mps, 0.0);
  EXPECT_EQ(c.act(ball_at(-150.0)).steer_deg, -20.0);
}

}  // namespace
}  // namespace gnp::sim

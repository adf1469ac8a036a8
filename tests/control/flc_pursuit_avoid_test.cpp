#include "control/flc_pursuit_avoid.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace gnp::control {
namespace {

TEST(FlcPursuitAvoid, PursuesLikeThePursuitSystemAwayFromWalls) {
  auto blend = test::make("flc-pursuit-avoid");
  auto pursuit = test::make("flc-pursuit");
  for (double angle = -150.0; angle <= 150.0; angle += 25.0) {
    const auto o = test::ball_at(angle, 0.6);  // the wall 0.5 m away, behind
    EXPECT_EQ(blend->act(o), pursuit->act(o)) << angle;
  }
}

TEST(FlcPursuitAvoid, BacksOffAWallAheadWhenTheBallIsFar) {
  auto blend = test::make("flc-pursuit-avoid");
  sim::observation o = test::ball_at(170.0, 1.0);
  o.wall_angle_deg = 0.0;
  o.wall_distance_m = 0.08;
  EXPECT_LT(blend->act(o).speed_mps, 0.0);
}

TEST(FlcPursuitAvoid, HalvesCloseToWallStepsNearWallsAndKeepsMostBalls) {
  const auto blend = test::run(*test::make("flc-pursuit-avoid"), "near-wall");
  const auto pursuit = test::run(*test::make("flc-pursuit"), "near-wall");
  EXPECT_LE(2 * blend.close, pursuit.close);
  EXPECT_GE(10 * blend.balls, 7 * pursuit.balls);
}

}  // namespace
}  // namespace gnp::control

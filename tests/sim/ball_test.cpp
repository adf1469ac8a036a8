#include "sim/ball.hpp"

#include <gtest/gtest.h>

#include "sim/world.hpp"
#include "test_util.hpp"

namespace gnp::sim {
namespace {

TEST(Ball, RollingBallStopsAtVSquaredOverTwoA) {
  for (const int substeps : {1, 4}) {
    for (const double v : {0.2, 0.5, 0.85}) {
      world_def def;
      def.substeps = substeps;
      world w(def);
      const double a = def.ball_rolling_friction * def.gravity_mps2;
      w.reset(robot_state::at(1.3, 0.15, 0.0), ball_state{0.1, 0.65, v, 0.0});
      int steps = 0;
      while (w.ball().speed_mps() > 0.0 && steps < 100000) {
        w.step(command::stop());
        ++steps;
      }
      ASSERT_LT(steps, 100000);
      const double expected = v * v / (2.0 * a);
      EXPECT_NEAR(w.ball().x_m - 0.1, expected, 0.01 * expected) << v << " " << substeps;
      EXPECT_EQ(w.ball().y_m, 0.65);
      // And it takes v / a seconds, to within a step.
      EXPECT_NEAR(steps * def.dt_s, v / a, 2.0 * def.dt_s);
    }
  }
}

TEST(Ball, StopsExactlyInsideTheLastSubstep) {
  ball_state b{0.0, 0.0, 0.03, 0.04};  // speed 0.05
  roll_ball(b, 1.0, 0.0, 1.0);         // would stop after 0.05 s
  EXPECT_NEAR(b.x_m, 0.6 * 0.05 * 0.05 / 2.0, 1e-15);
  EXPECT_NEAR(b.y_m, 0.8 * 0.05 * 0.05 / 2.0, 1e-15);
  EXPECT_EQ(b.speed_mps(), 0.0);
}

TEST(Ball, SnapsToRestBelowTheRestSpeed) {
  ball_state b{0.0, 0.0, 0.0105, 0.0};
  roll_ball(b, 0.3, 0.01, 1.0 / 60.0);  // 0.0105 - 0.005 < 0.01
  EXPECT_EQ(b.vx_mps, 0.0);
  ball_state fast{0.0, 0.0, 0.5, 0.0};
  roll_ball(fast, 0.3, 0.01, 1.0 / 60.0);
  EXPECT_NEAR(fast.vx_mps, 0.5 - 0.3 / 60.0, 1e-15);
}

TEST(Ball, FrictionlessBallKeepsItsVelocity) {
  ball_state b{0.0, 0.0, 0.5, -0.25};
  roll_ball(b, 0.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(b.x_m, 0.05);
  EXPECT_DOUBLE_EQ(b.y_m, -0.025);
  EXPECT_EQ(b.vx_mps, 0.5);
}

}  // namespace
}  // namespace gnp::sim

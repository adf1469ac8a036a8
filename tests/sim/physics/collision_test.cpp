#include "sim/physics/collision.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "core/rng.hpp"
#include "sim/world.hpp"

namespace gnp::sim {
namespace {

world_def frictionless() {
  world_def def;
  def.ball_rolling_friction = 0.0;
  return def;
}

TEST(Collision, WallBounceKeepsTheRestitutionRatio) {
  struct launch {
    int wall;
    double x, y, vx, vy;
    double nx, ny;  // inward normal
  };
  const launch cases[] = {{1, 0.7, 0.2, 0.1, -0.8, 0.0, 1.0},
                          {2, 1.3, 0.6, 0.9, 0.2, -1.0, 0.0},
                          {3, 0.5, 1.1, -0.3, 0.7, 0.0, -1.0},
                          {4, 0.2, 0.6, -0.6, -0.1, 1.0, 0.0}};
  for (const auto& c : cases) {
    world w(frictionless());
    w.reset(robot_state::at(0.75, 0.65, 0.0), ball_state{c.x, c.y, c.vx, c.vy});
    bool bounced = false;
    for (int i = 0; i < 120 && !bounced; ++i)
      bounced = w.step(command::stop()).ball_wall_bounce;
    ASSERT_TRUE(bounced) << c.wall;
    const double vn_before = c.vx * c.nx + c.vy * c.ny;
    const double vn_after = w.ball().vx_mps * c.nx + w.ball().vy_mps * c.ny;
    EXPECT_NEAR(vn_after / vn_before, -0.6, 1e-12) << c.wall;
    // Tangential velocity kept.
    EXPECT_NEAR(w.ball().vx_mps * c.ny - w.ball().vy_mps * c.nx, c.vx * c.ny - c.vy * c.nx, 1e-12);
    EXPECT_GE(testing::ball_gap(w), -1e-12);
  }
}

TEST(Collision, ClosestPointOnARotatedSquare) {
  const robot_state r = robot_state::at(1.0, 1.0, pi / 2.0);  // facing +y
  const double h = 0.0375;
  // Straight ahead (field +y): the middle of the front face.
  square_contact q = closest_on_square(r, h, 1.0, 1.1);
  EXPECT_NEAR(q.px_m, 1.0, 1e-15);
  EXPECT_NEAR(q.py_m, 1.0 + h, 1e-15);
  EXPECT_NEAR(q.ny, 1.0, 1e-15);
  EXPECT_NEAR(q.distance_m, 0.1 - h, 1e-15);
  // Beyond a corner: the corner, with a diagonal normal.
  const robot_state d = robot_state::at(0.0, 0.0, pi / 4.0);
  q = closest_on_square(d, h, 0.1, 0.0);  // along the diagonal between front and right faces
  EXPECT_NEAR(q.px_m, h * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(q.py_m, 0.0, 1e-15);
  EXPECT_NEAR(q.nx, 1.0, 1e-12);
  // Inside: through the nearest face, with a negative distance.
  q = closest_on_square(r, h, 1.03, 1.0);  // to the robot's right (field +x) by 3 cm
  EXPECT_NEAR(q.distance_m, -(h - 0.03), 1e-15);
  EXPECT_NEAR(q.nx, 1.0, 1e-12);
  EXPECT_NEAR(q.px_m, 1.0 + h, 1e-15);
}

TEST(Collision, DrivingIntoTheBallMovesItAway) {
  world w{world_def{}};
  w.reset(robot_state::at(0.4, 0.65, 0.0), ball_state{0.55, 0.65, 0.0, 0.0});
  bool touched = false;
  for (int i = 0; i < 30; ++i)
    touched = w.step(wheel_speeds{0.6, 0.6}).ball_contact || touched;
  EXPECT_TRUE(touched);
  EXPECT_GT(w.ball().x_m, 0.60);
  EXPECT_GT(w.ball().vx_mps, 0.5);  // kicked faster than the robot (restitution 0.7)
  EXPECT_NEAR(w.ball().y_m, 0.65, 1e-12);
  // Never left overlapping the robot.
  EXPECT_GE(closest_on_square(w.robot(), 0.0375, w.ball().x_m, w.ball().y_m).distance_m,
            w.def().ball_radius_m - 1e-12);
}

TEST(Collision, RobotKickRestitution) {
  // A ball at rest hit by a robot moving at v leaves at (1 + e) v.
  ball_state b{0.058, 0.0, 0.0, 0.0};
  robot_state r = robot_state::at(0.0, 0.0, 0.0);
  r.left_mps = r.right_mps = 0.5;
  EXPECT_TRUE(collide_robot_ball(r, 0.0375, 0.075, b, 0.02135, 0.7));
  EXPECT_NEAR(b.vx_mps, 1.7 * 0.5, 1e-12);
  EXPECT_NEAR(b.x_m, 0.0375 + 0.02135, 1e-15);
  // A ball moving away faster than the robot is not slowed.
  ball_state away{0.058, 0.0, 0.9, 0.0};
  collide_robot_ball(r, 0.0375, 0.075, away, 0.02135, 0.7);
  EXPECT_EQ(away.vx_mps, 0.9);
}

TEST(Collision, SpinningRobotSwipesTheBallSideways) {
  ball_state b{0.0, 0.0375 + 0.021, 0.0, 0.0};  // just touching the left face
  robot_state r = robot_state::at(0.0, 0.0, 0.0);
  r.left_mps = -0.3;
  r.right_mps = 0.3;  // spinning counter-clockwise: the front of the left face moves outwards
  b.x_m = 0.03;       // near the front-left corner
  EXPECT_TRUE(collide_robot_ball(r, 0.0375, 0.075, b, 0.02135, 0.7));
  EXPECT_GT(b.vy_mps, 0.0);
}

TEST(Collision, RobotIsPushedOutOfTheWallAndSlides) {
  world w{world_def{}};
  w.reset(robot_state::at(1.3, 0.65, 0.3), testing::parked_ball());
  int contacts = 0;
  for (int i = 0; i < 120; ++i) {
    const step_events ev = w.step(wheel_speeds{0.8, 0.8});
    if (ev.wall_contact) {
      ++contacts;
      EXPECT_EQ(ev.contact_wall, 2);
    }
    EXPECT_GE(testing::robot_gap(w), -1e-12);
  }
  EXPECT_GT(contacts, 50);
  // It slid up along wall 2.
  EXPECT_GT(w.robot().y_m, 0.9);
}

TEST(Collision, BallSqueezedAgainstAWallStaysInTheField) {
  world w{world_def{}};
  w.reset(robot_state::at(1.3, 0.65, 0.0), ball_state{1.42, 0.65, 0.0, 0.0});
  for (int i = 0; i < 120; ++i) {
    w.step(wheel_speeds{1.0, 1.0});
    EXPECT_GE(testing::ball_gap(w), -1e-12);
    EXPECT_GE(testing::robot_gap(w), -1e-12);
  }
}

}  // namespace
}  // namespace gnp::sim

#include "sim/sensors.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/world.hpp"

namespace gnp::sim {
namespace {

observation look(const robot_state& r, const ball_state& b, double corner_m = 0.0) {
  const field f(1.5, 1.3, corner_m, 0.0);
  observation o;
  sense(f, 0.0375, 0.075, r, b, o);
  return o;
}

robot_state at_deg(double x, double y, double heading_deg) {
  return robot_state::at(x, y, heading_deg * rad_per_deg);
}

ball_state ball_at(double x, double y) {
  return ball_state{x, y, 0.0, 0.0};
}

TEST(Sensors, BallAngleIsPositiveToTheLeft) {
  const robot_state r = at_deg(0.75, 0.65, 0.0);
  EXPECT_NEAR(look(r, ball_at(1.05, 0.65)).ball_angle_deg, 0.0, 1e-12);
  EXPECT_NEAR(look(r, ball_at(0.75, 0.95)).ball_angle_deg, 90.0, 1e-12);
  EXPECT_NEAR(look(r, ball_at(0.75, 0.35)).ball_angle_deg, -90.0, 1e-12);
  EXPECT_NEAR(look(r, ball_at(1.05, 0.95)).ball_angle_deg, 45.0, 1e-12);
  EXPECT_NEAR(look(r, ball_at(0.75, 0.95)).ball_distance_m, 0.3, 1e-12);
  // Facing up the field, a ball towards wall 2 is to the right.
  EXPECT_NEAR(look(at_deg(0.75, 0.65, 90.0), ball_at(1.05, 0.65)).ball_angle_deg, -90.0, 1e-12);
}

TEST(Sensors, BallStraightBehindReadsPlus180) {
  EXPECT_EQ(look(at_deg(0.75, 0.65, 0.0), ball_at(0.45, 0.65)).ball_angle_deg, 180.0);
  const robot_state west = robot_state::at(0.75, 0.65, pi);
  EXPECT_EQ(look(west, ball_at(1.05, 0.65)).ball_angle_deg, 180.0);
  // Just left of behind is near +180, just right of it near -180.
  const double left = look(at_deg(0.75, 0.65, 0.0), ball_at(0.45, 0.651)).ball_angle_deg;
  const double right = look(at_deg(0.75, 0.65, 0.0), ball_at(0.45, 0.649)).ball_angle_deg;
  EXPECT_GT(left, 179.0);
  EXPECT_LE(left, 180.0);
  EXPECT_LT(right, -179.0);
  EXPECT_GT(right, -180.0);
}

TEST(Sensors, AnglesWrapAcross180) {
  // Heading 170 degrees, ball in the field direction -170 degrees: 20 degrees to the left.
  const robot_state r = at_deg(0.75, 0.65, 170.0);
  const double dir = -170.0 * rad_per_deg;
  const observation o = look(r, ball_at(0.75 + 0.3 * std::cos(dir), 0.65 + 0.3 * std::sin(dir)));
  EXPECT_NEAR(o.ball_angle_deg, 20.0, 1e-9);
  // And the mirror image: heading -170, ball at +170 is 20 degrees to the right.
  const robot_state m = at_deg(0.75, 0.65, -170.0);
  const double mdir = 170.0 * rad_per_deg;
  EXPECT_NEAR(
      look(m, ball_at(0.75 + 0.3 * std::cos(mdir), 0.65 + 0.3 * std::sin(mdir))).ball_angle_deg,
      -20.0, 1e-9);
}

TEST(Sensors, HeadingIsAbsoluteInTheFieldFrame) {
  const ball_state b = ball_at(0.2, 0.2);
  EXPECT_NEAR(look(at_deg(0.75, 0.65, 30.0), b).heading_deg, 30.0, 1e-12);
  EXPECT_NEAR(look(at_deg(0.75, 0.65, -90.0), b).heading_deg, -90.0, 1e-12);
  EXPECT_EQ(look(robot_state::at(0.75, 0.65, pi), b).heading_deg, 180.0);
  EXPECT_EQ(look(robot_state::at(0.75, 0.65, -pi), b).heading_deg, 180.0);
  EXPECT_NEAR(look(at_deg(0.75, 0.65, 270.0), b).heading_deg, -90.0, 1e-12);
}

TEST(Sensors, EachOfTheFourWalls) {
  struct wall_case {
    double x, y;
    int wall;
    double distance;
    double angle_at_heading_0;
    double angle_at_heading_90;
  };
  const wall_case cases[] = {{0.75, 0.10, 1, 0.10, -90.0, 180.0},
                             {1.42, 0.65, 2, 0.08, 0.0, -90.0},
                             {0.60, 1.24, 3, 0.06, 90.0, 0.0},
                             {0.05, 0.70, 4, 0.05, 180.0, 90.0}};
  const ball_state b = ball_at(0.75, 0.65);
  for (const auto& c : cases) {
    const observation o0 = look(at_deg(c.x, c.y, 0.0), b);
    EXPECT_EQ(o0.nearest_wall, c.wall);
    EXPECT_NEAR(o0.wall_distance_m, c.distance, 1e-12) << c.wall;
    EXPECT_NEAR(o0.wall_angle_deg, c.angle_at_heading_0, 1e-12) << c.wall;
    EXPECT_NEAR(o0.wall_clearance_m, c.distance - 0.0375, 1e-12) << c.wall;
    const observation o90 = look(at_deg(c.x, c.y, 90.0), b);
    EXPECT_EQ(o90.nearest_wall, c.wall);
    EXPECT_NEAR(o90.wall_angle_deg, c.angle_at_heading_90, 1e-12) << c.wall;
  }
}

TEST(Sensors, ClearanceOfATurnedBody) {
  // At 45 degrees the corners reach h * sqrt(2) towards the wall.
  const observation o = look(at_deg(0.75, 0.1, 45.0), ball_at(0.3, 0.9));
  EXPECT_NEAR(o.wall_clearance_m, 0.1 - 0.0375 * std::sqrt(2.0), 1e-12);
  // Touching or pushed into the wall reads 0, never negative.
  EXPECT_EQ(look(at_deg(0.75, 0.03, 0.0), ball_at(0.3, 0.9)).wall_clearance_m, 0.0);
}

TEST(Sensors, CornerWallsAreWallsToo) {
  const observation o = look(at_deg(0.1, 0.1, 0.0), ball_at(0.75, 0.65), 0.07);
  EXPECT_EQ(o.nearest_wall, 5);
  EXPECT_NEAR(o.wall_distance_m, (0.2 - 0.07) / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(o.wall_angle_deg, -135.0, 1e-12);
}

TEST(Sensors, SpeedAndTurnRate) {
  robot_state r = at_deg(0.5, 0.5, 0.0);
  r.left_mps = 0.2;
  r.right_mps = 0.5;
  const observation o = look(r, ball_at(1.0, 1.0));
  EXPECT_NEAR(o.speed_mps, 0.35, 1e-15);
  EXPECT_NEAR(o.turn_rate_dps, 0.3 / 0.075 * deg_per_rad, 1e-12);
  r.left_mps = r.right_mps = -0.4;
  EXPECT_NEAR(look(r, ball_at(1.0, 1.0)).speed_mps, -0.4, 1e-15);
}

TEST(Sensors, WorldSensesItsState) {
  world w{world_def{}};
  w.reset(at_deg(0.4, 0.65, 0.0), ball_at(0.7, 0.95));
  observation o;
  w.sense(o);
  EXPECT_NEAR(o.ball_angle_deg, 45.0, 1e-12);
  EXPECT_EQ(o.robot_x_m, 0.4);
  EXPECT_EQ(o.ball_y_m, 0.95);
}

}  // namespace
}  // namespace gnp::sim

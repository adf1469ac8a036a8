#include "sim/field.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gnp::sim {
namespace {

TEST(Field, FourWallsNumberedBottomRightTopLeft) {
  const field f(1.5, 1.3, 0.0, 0.0);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_DOUBLE_EQ(f.find(1)->distance(0.7, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(f.find(2)->distance(1.4, 0.2), 1.5 - 1.4);
  EXPECT_DOUBLE_EQ(f.find(3)->distance(0.7, 1.0), 1.3 - 1.0);
  EXPECT_DOUBLE_EQ(f.find(4)->distance(0.1, 0.2), 0.1);
  EXPECT_EQ(f.find(5), nullptr);
  double d = 0.0;
  EXPECT_EQ(f.nearest(1.45, 0.6, d).id, 2);
  EXPECT_NEAR(d, 0.05, 1e-15);
  // A tie goes to the lower id.
  EXPECT_EQ(f.nearest(0.1, 0.1, d).id, 1);
}

TEST(Field, CornerTrianglesCutTheCorners) {
  const field f(1.5, 1.3, 0.07, 0.0);
  ASSERT_EQ(f.size(), 8u);
  // A point on each hypotenuse is at distance 0 from its corner wall.
  EXPECT_NEAR(f.find(5)->distance(0.035, 0.035), 0.0, 1e-15);
  EXPECT_NEAR(f.find(6)->distance(1.5 - 0.035, 0.035), 0.0, 1e-15);
  EXPECT_NEAR(f.find(7)->distance(1.5 - 0.035, 1.3 - 0.035), 0.0, 1e-15);
  EXPECT_NEAR(f.find(8)->distance(0.035, 1.3 - 0.035), 0.0, 1e-15);
  // The field centre is well inside every corner wall.
  for (const wall& w : f)
    EXPECT_GT(w.distance(0.75, 0.65), 0.5);
  double d = 0.0;
  EXPECT_EQ(f.nearest(0.04, 0.04, d).id, 5);
}

TEST(Field, GoalsAreOnWallsTwoAndFour) {
  const field f(1.5, 1.3, 0.0, 0.4);
  EXPECT_EQ(f.goal_at(2, 0.65), 2);
  EXPECT_EQ(f.goal_at(4, 0.5), 4);
  EXPECT_EQ(f.goal_at(4, 0.3), 0);
  EXPECT_EQ(f.goal_at(1, 0.65), 0);
  EXPECT_EQ(field(1.5, 1.3, 0.0, 0.0).goal_at(2, 0.65), 0);
}

}  // namespace
}  // namespace gnp::sim

#include "sim/geometry.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gnp::sim {
namespace {

TEST(Geometry, WrapDegIsHalfOpenAt180) {
  EXPECT_EQ(wrap_deg(180.0), 180.0);
  EXPECT_EQ(wrap_deg(-180.0), 180.0);
  EXPECT_EQ(wrap_deg(540.0), 180.0);
  EXPECT_DOUBLE_EQ(wrap_deg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(wrap_deg(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(wrap_deg(725.0), 5.0);
  EXPECT_EQ(wrap_deg(-0.5), -0.5);
}

TEST(Geometry, WrapRadIsHalfOpenAtPi) {
  EXPECT_EQ(wrap_rad(pi), pi);
  EXPECT_EQ(wrap_rad(-pi), pi);
  EXPECT_NEAR(wrap_rad(3.0 * pi + 0.25), -pi + 0.25, 1e-12);
}

TEST(Geometry, SincMatchesTheLibraryEverywhere) {
  for (double h = -1.0; h <= 1.0; h += 0.001) {
    const sinc_pair t = sinc_sin_cos(h);
    EXPECT_NEAR(t.sin, std::sin(h), 1e-15);
    EXPECT_NEAR(t.cos, std::cos(h), 1e-15);
    if (h != 0.0) {
      EXPECT_NEAR(t.sinc, std::sin(h) / h, 1e-15);
    }
  }
  EXPECT_EQ(sinc_sin_cos(0.0).sinc, 1.0);
  EXPECT_EQ(sinc_sin_cos(0.0).sin, 0.0);
}

}  // namespace
}  // namespace gnp::sim

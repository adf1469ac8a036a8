#include "sim/controllers/idle.hpp"

#include <gtest/gtest.h>

namespace gnp::sim {
namespace {

TEST(IdleController, AlwaysStops) {
  idle_controller c;
  observation o;
  o.ball_angle_deg = 45.0;
  EXPECT_EQ(c.act(o), command::stop());
  EXPECT_EQ(to_wheel_speeds(c.act(o), 0.075, 1.0, 1.0 / 60.0), (wheel_speeds{0.0, 0.0}));
}

}  // namespace
}  // namespace gnp::sim

#include "fitness/rewards/pursuit_reward.hpp"

#include <gtest/gtest.h>

namespace gnp::fitness {
namespace {

TEST(PursuitReward, RewardsReachesAndProgress) {
  auto r = reward_registry().create("pursuit_reward", "reward");
  sim::observation a, b;
  a.ball_angle_deg = 90;
  a.ball_distance_m = 0.5;
  b.ball_angle_deg = -45;
  b.ball_distance_m = 0.4;
  EXPECT_DOUBLE_EQ(r->reward(a, {}, b), 45.0 / 180.0 + 5.0 * 0.1);
  EXPECT_DOUBLE_EQ(r->reward(b, {}, a), -(45.0 / 180.0 + 5.0 * 0.1));
  b.events.ball_reached = true;
  b.events.ball_respawned = true;  // the jump after a respawn is not the robot's doing
  EXPECT_DOUBLE_EQ(r->reward(a, {}, b), 1.0);
  auto w = reward_registry().create(
      {{"id", "pursuit_reward"}, {"params", {{"wall_penalty", 0.5}, {"distance_weight", 0.0}}}},
      "reward");
  b = a;
  b.events.wall_contact = true;
  EXPECT_DOUBLE_EQ(w->reward(a, {}, b), -0.5);
  EXPECT_DOUBLE_EQ(w->clone()->reward(a, {}, b), -0.5);
}

}  // namespace
}  // namespace gnp::fitness

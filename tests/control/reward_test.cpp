#include "control/reward.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "test_util.hpp"

namespace gnp::control {
namespace {

double reward_of(const nlohmann::json& spec, const sim::observation& before,
                 const sim::observation& after) {
  auto r = reward_registry().create(spec, "reward");
  return r->reward(before, sim::command::stop(), after);
}

TEST(Reward, PursuitRewardsFacingClosingInAndReaching) {
  sim::observation before = test::ball_at(30.0, 0.50);
  sim::observation after = test::ball_at(-45.0, 0.49);
  after.time_s = 0.1;
  EXPECT_DOUBLE_EQ(reward_of("pursuit", before, after), 0.5);
  EXPECT_DOUBLE_EQ(
      reward_of({{"id", "pursuit"}, {"params", {{"progress_weight", 2.0}}}}, before, after),
      0.5 + 2.0 * (0.50 - 0.49) / 0.1);
  after.events.ball_reached = true;
  EXPECT_DOUBLE_EQ(
      reward_of({{"id", "pursuit"}, {"params", {{"reach_bonus", 4.0}}}}, before, after), 4.0);
}

TEST(Reward, WallAvoidancePenalisesProximityAndContact) {
  sim::observation before, after;
  after.speed_mps = 0.5;
  after.wall_clearance_m = 0.30;
  EXPECT_DOUBLE_EQ(reward_of("wall-avoidance", before, after), 0.2 * 0.5);
  after.wall_clearance_m = 0.05;
  after.events.wall_contact = true;
  EXPECT_NEAR(reward_of("wall-avoidance", before, after), 0.1 - (1.0 - 0.05 / 0.15) - 1.0, 1e-12);
  after.speed_mps = -0.3;  // reversing earns nothing
  EXPECT_NEAR(reward_of("wall-avoidance", before, after), -(1.0 - 0.05 / 0.15) - 1.0, 1e-12);
}

TEST(Reward, PursuitAvoidCombinesBoth) {
  sim::observation before = test::ball_at(0.0, 0.5);
  sim::observation after = test::ball_at(90.0, 0.5);
  after.time_s = 1.0 / 60.0;
  after.wall_clearance_m = 0.04;
  EXPECT_NEAR(
      reward_of({{"id", "pursuit-avoid"}, {"params", {{"avoid_weight", 2.0}}}}, before, after),
      0.0 - 2.0 * (1.0 - 0.04 / 0.10), 1e-12);
  EXPECT_THROW(reward_of({{"id", "pursuit-avoid"}, {"params", {{"safe", 1}}}}, before, after),
               input_error);
  EXPECT_THROW(reward_of("no-such-reward", before, after), input_error);
}

TEST(Reward, PursuitProgressRewardsReachesAndProgressOnly) {
  auto r = reward_registry().create("pursuit-progress", "reward");
  sim::observation a, b;
  a.ball_angle_deg = 90;
  a.ball_distance_m = 0.5;
  b.ball_angle_deg = -45;
  b.ball_distance_m = 0.4;
  EXPECT_DOUBLE_EQ(r->reward(a, {}, b), 45.0 / 180.0 + 5.0 * 0.1);
  EXPECT_DOUBLE_EQ(r->reward(b, {}, a), -(45.0 / 180.0 + 5.0 * 0.1));
  EXPECT_EQ(r->reward(a, {}, a), 0.0);  // standing still earns nothing, facing or not
  b.events.ball_reached = true;
  b.events.ball_respawned = true;  // the jump after a respawn is not the robot's doing
  EXPECT_DOUBLE_EQ(r->reward(a, {}, b), 1.0);
  auto w = reward_registry().create(
      {{"id", "pursuit-progress"}, {"params", {{"wall_penalty", 0.5}, {"distance_weight", 0.0}}}},
      "reward");
  b = a;
  b.events.wall_contact = true;
  EXPECT_DOUBLE_EQ(w->reward(a, {}, b), -0.5);
}

}  // namespace
}  // namespace gnp::control

#include "fitness/functions/step_features.hpp"

#include <gtest/gtest.h>

namespace gnp::fitness {
namespace {

TEST(StepFeatures, ValuesFollowTheDocumentedTable) {
  sim::observation before, after;
  before.time_s = 1.0;
  before.ball_distance_m = 0.50;
  after.time_s = 1.25;
  after.ball_distance_m = 0.40;
  after.ball_angle_deg = -30.0;
  after.wall_angle_deg = -100.0;
  after.wall_distance_m = 0.2;
  after.wall_clearance_m = 0.04;
  after.speed_mps = -0.3;
  after.turn_rate_dps = -45.0;
  after.events.wall_contact = true;
  auto v = [&](step_feature f) { return step_feature_value(f, before, after, 0.05); };
  EXPECT_DOUBLE_EQ(v(step_feature::ball_angle_deg), -30.0);
  EXPECT_DOUBLE_EQ(v(step_feature::abs_ball_angle_deg), 30.0);
  EXPECT_DOUBLE_EQ(v(step_feature::ball_distance_m), 0.40);
  EXPECT_DOUBLE_EQ(v(step_feature::ball_distance_change_m), 0.40 - 0.50);
  EXPECT_DOUBLE_EQ(v(step_feature::ball_approach_mps), (0.50 - 0.40) / 0.25);
  EXPECT_DOUBLE_EQ(v(step_feature::wall_angle_deg), -100.0);
  EXPECT_DOUBLE_EQ(v(step_feature::abs_wall_angle_deg), 100.0);
  EXPECT_DOUBLE_EQ(v(step_feature::wall_distance_m), 0.2);
  EXPECT_DOUBLE_EQ(v(step_feature::wall_clearance_m), 0.04);
  EXPECT_DOUBLE_EQ(v(step_feature::forward_speed_mps), -0.3);
  EXPECT_DOUBLE_EQ(v(step_feature::abs_turn_rate_dps), 45.0);
  EXPECT_DOUBLE_EQ(v(step_feature::wall_contact), 1.0);
  EXPECT_DOUBLE_EQ(v(step_feature::close_to_wall), 1.0);
  EXPECT_DOUBLE_EQ(step_feature_value(step_feature::close_to_wall, before, after, 0.04), 0.0);
  EXPECT_DOUBLE_EQ(v(step_feature::ball_contact), 0.0);
  // No elapsed time: no closing speed rather than a division by zero.
  EXPECT_DOUBLE_EQ(step_feature_value(step_feature::ball_approach_mps, after, after, 0.05), 0.0);
}

TEST(StepFeatures, NamesRoundTripAndDistanceChangesAreUndefinedOnAJump) {
  for (std::size_t i = 0; i < step_feature_names.size(); ++i) {
    const auto f = find_step_feature(step_feature_names[i]);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(name_of(*f), step_feature_names[i]);
    EXPECT_NE(known_step_features().find(step_feature_names[i]), std::string::npos);
  }
  EXPECT_FALSE(find_step_feature("abs_turn_rate").has_value());
  sim::observation after;
  EXPECT_TRUE(defined(step_feature::ball_approach_mps, after));
  after.events.ball_reached = true;
  EXPECT_FALSE(defined(step_feature::ball_approach_mps, after));
  EXPECT_FALSE(defined(step_feature::ball_distance_change_m, after));
  EXPECT_TRUE(defined(step_feature::ball_distance_m, after));
  after.events.ball_reached = false;
  after.events.ball_respawned = true;
  EXPECT_FALSE(defined(step_feature::ball_approach_mps, after));
}

}  // namespace
}  // namespace gnp::fitness

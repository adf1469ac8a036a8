#include "sim/world.hpp"

#include <algorithm>
#include <cstring>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "sim/controllers/random.hpp"
#include "sim/scenarios/random.hpp"
#include "test_util.hpp"

namespace gnp::sim {
namespace {

std::string error_of(const world_def& d) {
  try {
    validate(d);
  } catch (const input_error& e) {
    return e.what();
  }
  return "";
}

TEST(World, DefaultsAreTheFiraSmallLeague) {
  const world_def d;
  EXPECT_EQ(d.field_width_m, 1.50);
  EXPECT_EQ(d.field_height_m, 1.30);
  EXPECT_EQ(d.robot_size_m, 0.075);
  EXPECT_EQ(d.wheel_separation_m, 0.075);
  EXPECT_EQ(d.wheel_speed_limit_mps, 1.0);
  EXPECT_EQ(d.ball_radius_m, 0.02135);
  EXPECT_DOUBLE_EQ(d.dt_s, 1.0 / 60.0);
  EXPECT_EQ(error_of(d), "");
}

TEST(World, ValidationNamesTheField) {
  world_def d;
  d.field_width_m = 0.0;
  EXPECT_EQ(error_of(d), "world.field_width_m: must be > 0, got 0");
  d = {};
  d.field_height_m = -1.5;
  EXPECT_EQ(error_of(d), "world.field_height_m: must be > 0, got -1.5");
  d = {};
  d.dt_s = 0.0;
  EXPECT_EQ(error_of(d), "world.dt_s: must be > 0, got 0");
  d = {};
  d.robot_size_m = 2.0;
  EXPECT_NE(error_of(d).find("world.robot_size_m: robot"), std::string::npos) << error_of(d);
  EXPECT_NE(error_of(d).find("does not fit the field"), std::string::npos);
  d = {};
  d.robot_size_m = 0.0;
  EXPECT_EQ(error_of(d), "world.robot_size_m: must be > 0, got 0");
  d = {};
  d.substeps = 0;
  EXPECT_EQ(error_of(d), "world.substeps: must be >= 1, got 0");
  d = {};
  d.ball_wall_restitution = 1.5;
  EXPECT_EQ(error_of(d), "world.ball_wall_restitution: must be in [0, 1], got 1.5");
  d = {};
  d.wheel_speed_limit_mps = 0.0;
  EXPECT_EQ(error_of(d), "world.wheel_speed_limit_mps: must be > 0, got 0");
  d = {};
  d.corner_size_m = 0.8;
  EXPECT_NE(error_of(d).find("world.corner_size_m"), std::string::npos);
  EXPECT_THROW(world{d}, input_error);
}

TEST(World, JsonRoundTripAndPathsInErrors) {
  world_def d;
  d.field_width_m = 2.2;
  d.substeps = 4;
  d.wheel_accel_limit_mps2 = 8.0;
  EXPECT_EQ(world_def_from_json(to_json(d)), d);
  EXPECT_EQ(world_def_from_json(nullptr), world_def{});
  try {
    world_def_from_json({{"field_width_m", 0}}, "config.world");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "config.world.field_width_m: must be > 0, got 0");
  }
  try {
    world_def_from_json({{"field_widht_m", 1.0}});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "world.field_widht_m");
  }
  try {
    world_def_from_json({{"substeps", "many"}});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "world.substeps");
  }
  EXPECT_EQ(world_schema().params().size(), 16u);
}

// Over 1e5 steps of random wheel commands, with respawns of a kicked ball, neither body leaves the
// field or sinks into a wall by more than 1 mm (it never does by more than rounding).
void stays_in_field(const world_def& def) {
  world w(def);
  const random_scenario sc(def, 0.05, 0.3);
  random_controller ctrl(6, 1.0);
  episode_context ctx;
  ctx.seed = 11;
  ctrl.reset(ctx);
  double worst = 0.0;
  std::uint64_t ball_contacts = 0;
  for (std::uint64_t episode = 0; episode < 10; ++episode) {
    const start_state s = sc.start(5, episode);
    w.reset(s.robot, s.ball);
    observation obs;
    for (int i = 0; i < 10000; ++i) {
      w.sense(obs);
      const step_events ev = w.step(ctrl.act(obs));
      ball_contacts += ev.ball_contact ? 1 : 0;
      worst = std::min({worst, testing::robot_gap(w), testing::ball_gap(w)});
      ASSERT_GT(testing::robot_gap(w), -0.001);
      ASSERT_GT(testing::ball_gap(w), -0.001);
    }
  }
  EXPECT_GT(worst, -1e-9);
  EXPECT_GT(ball_contacts, 0u);  // the test exercised the robot-ball contact
}

TEST(World, RandomCommandsNeverLeaveTheField) {
  stays_in_field(world_def{});
}

TEST(World, RandomCommandsNeverLeaveAFieldWithCornersAndSubsteps) {
  world_def def;
  def.corner_size_m = 0.07;
  def.substeps = 3;
  def.wheel_accel_limit_mps2 = 10.0;
  stays_in_field(def);
}

TEST(World, SameInputsSameBytes) {
  world a{world_def{}};
  world b{world_def{}};
  gnp::rng r(3);
  for (int i = 0; i < 2000; ++i) {
    const wheel_speeds cmd{r.uniform(-1, 1), r.uniform(-1, 1)};
    a.step(cmd);
    b.step(cmd);
  }
  EXPECT_EQ(std::memcmp(&a.robot(), &b.robot(), sizeof(robot_state)), 0);
  EXPECT_EQ(std::memcmp(&a.ball(), &b.ball(), sizeof(ball_state)), 0);
}

TEST(World, GoalEventWhenTheBallHitsTheMouth) {
  world_def def;
  def.goal_width_m = 0.4;
  def.ball_rolling_friction = 0.0;
  world w(def);
  w.reset(robot_state::at(0.3, 0.3, 0.0), ball_state{1.2, 0.65, 0.8, 0.0});
  int goal = 0;
  for (int i = 0; i < 60 && goal == 0; ++i)
    goal = w.step(command::stop()).goal;
  EXPECT_EQ(goal, 2);
  // Off the mouth, a bounce but no goal.
  w.reset(robot_state::at(0.3, 0.3, 0.0), ball_state{1.2, 1.1, 0.8, 0.0});
  bool bounce = false;
  for (int i = 0; i < 60; ++i) {
    const step_events ev = w.step(command::stop());
    EXPECT_EQ(ev.goal, 0);
    bounce = bounce || ev.ball_wall_bounce;
  }
  EXPECT_TRUE(bounce);
}

}  // namespace
}  // namespace gnp::sim

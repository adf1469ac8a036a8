#include "control/flc_controller.hpp"

#include <gtest/gtest.h>

#include "control/shipped_systems.hpp"
#include "core/error.hpp"
#include "fuzzy/fll.hpp"
#include "test_util.hpp"

namespace gnp::control {
namespace {

TEST(FlcPursuit, SteersTowardsTheBallAndSlowsForSharpTurns) {
  auto c = test::make("flc-pursuit");
  c->reset({});
  const auto left = c->act(test::ball_at(40.0, 0.5));
  const auto right = c->act(test::ball_at(-40.0, 0.5));
  const auto ahead = c->act(test::ball_at(0.0, 1.0));
  const auto behind = c->act(test::ball_at(170.0, 1.0));
  EXPECT_EQ(left.mode, sim::command_mode::steer);
  EXPECT_GT(left.steer_deg, 5.0);
  EXPECT_NEAR(right.steer_deg, -left.steer_deg, 1e-9);  // the tables are symmetric
  EXPECT_NEAR(ahead.steer_deg, 0.0, 1e-9);
  EXPECT_GT(ahead.speed_mps, 0.8);
  EXPECT_GT(behind.steer_deg, 20.0);
  EXPECT_LT(behind.speed_mps, 0.1);
  EXPECT_LT(left.speed_mps, ahead.speed_mps);
}

TEST(FlcPursuit, DescribesTheStrongestRuleOfTheLastStep) {
  auto c = test::make("flc-pursuit");
  c->reset({});
  c->act(test::ball_at(-170.0, 0.05));
  // Far to the right and very near: only NL x VN (the first rule of the table) fires fully.
  EXPECT_EQ(
      c->describe_last_action().rfind(
          "rule 1 (1.00): if ball_angle is NL and ball_distance is VN then steering is NL", 0),
      0u)
      << c->describe_last_action();
  // 10 degrees at 0.6 m: ZE, PS, M and F all hold 0.5, so four rules fire at 0.5; the first of
  // them in the table is the one named.
  c->act(test::ball_at(10.0, 0.6));
  const std::string ahead = c->describe_last_action();
  EXPECT_NE(ahead.find("(0.50): if ball_angle is ZE and ball_distance is M then"),
            std::string::npos)
      << ahead;
  EXPECT_NE(ahead.find("; 4 rules fire"), std::string::npos) << ahead;
  // The description reads what the last act saw, and a clone describes its own last act.
  auto d = c->clone();
  EXPECT_EQ(d->describe_last_action(), ahead);
  d->act(test::ball_at(-170.0, 0.05));
  EXPECT_EQ(c->describe_last_action(), ahead);
}

TEST(FlcPursuit, ClonesActTheSame) {
  auto a = test::make("flc-pursuit");
  auto b = a->clone();
  for (double angle = -180.0; angle <= 180.0; angle += 7.5) {
    const auto o = test::ball_at(angle, 0.3);
    EXPECT_EQ(a->act(o), b->act(o)) << angle;
  }
  EXPECT_TRUE(a->to_json().is_null());
  EXPECT_FALSE(a->learns());
}

TEST(FlcPursuit, ReachesAtLeastAsManyBallsAsProportionalPursuitOnTheTestSet) {
  const auto flc = test::run(*test::make("flc-pursuit"), "test-set");
  const auto pursue = test::run(*test::make("pursue"), "test-set");
  EXPECT_GE(flc.balls, pursue.balls);
  EXPECT_LT(flc.mean_abs_angle_deg, 20.0);
}

TEST(FlcAvoid, TurnsAwayFromAWallAheadAndBacksOff) {
  auto c = test::make("flc-avoid");
  sim::observation o = test::ball_at(0.0, 1.0);
  o.wall_distance_m = 0.06;
  o.wall_angle_deg = 20.0;  // wall ahead, to the left
  const auto cmd = c->act(o);
  EXPECT_LT(cmd.steer_deg, -10.0);
  EXPECT_LT(cmd.speed_mps, 0.0);
  o.wall_angle_deg = 180.0;  // wall behind
  EXPECT_GT(c->act(o).speed_mps, 0.5);
}

TEST(FlcController, RefusesSystemsWithoutTheOutputsOrWithUnknownInputs) {
  fuzzy::system s = load_fuzzy_system("configs/fuzzy/flc-pursuit.fll");
  fuzzy::system no_speed = s;
  no_speed.outputs.pop_back();
  EXPECT_THROW(flc_controller(no_speed, "x.fll"), input_error);
  fuzzy::system bad_input = s;
  bad_input.inputs[0].name = "angle";
  try {
    flc_controller c(bad_input, "x.fll");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.fll"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("angle"), std::string::npos);
  }
  EXPECT_THROW(test::make(nlohmann::json{{"id", "flc-pursuit"},
                                         {"params", {{"system", "no/such/file.fll"}}}}),
               input_error);
}

TEST(ShippedSystems, EveryShippedFileIsCompiledInAndMatchesTheSourceTree) {
  ASSERT_FALSE(shipped_fuzzy_files().empty());
  for (const auto& f : shipped_fuzzy_files()) {
    const auto from_disk = load_fuzzy_system(test::source(std::string(f.path)));
    EXPECT_EQ(from_disk, fuzzy::parse_fll(f.text, f.path)) << f.path;
  }
  EXPECT_TRUE(shipped_text("configs/fuzzy/none.fll").empty());
}

}  // namespace
}  // namespace gnp::control

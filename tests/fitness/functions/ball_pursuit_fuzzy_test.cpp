#include "fitness/functions/ball_pursuit_fuzzy.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp::fitness {
namespace {

constexpr double dt = 1.0 / 60.0;

// One step ending with the ball at `angle_deg`, having closed in at `approach_mps`.
struct step {
  double angle_deg;
  double approach_mps;
  bool reached = false;
};

episode_score run(fitness_function& f, const std::vector<step>& steps) {
  f.begin();
  sim::observation before;
  before.ball_distance_m = 1.0;
  for (const step& s : steps) {
    sim::observation after = before;
    after.step += 1;
    after.time_s += dt;
    after.ball_angle_deg = s.angle_deg;
    after.ball_distance_m = before.ball_distance_m - s.approach_mps * dt;
    after.events.ball_reached = s.reached;
    after.events.ball_respawned = s.reached;
    if (s.reached) after.ball_distance_m = 1.2;  // the new ball
    f.observe(before, {}, after);
    before = after;
  }
  return f.finish();
}

double per_step(double angle_deg, double approach_mps) {
  auto f = fitness_function_registry().create("ball-pursuit-fuzzy", "f");
  return run(*f, {{angle_deg, approach_mps}}).score;
}

TEST(BallPursuitFuzzy, FacingAndApproachingScoresHighest) {
  EXPECT_NEAR(per_step(0.0, 0.8), 1.0, 1e-12);
  EXPECT_NEAR(per_step(-5.0, 0.6), 1.0, 1e-12);  // the sign of the angle does not matter
  EXPECT_NEAR(per_step(0.0, 0.0), 0.25, 1e-12);  // facing the ball, standing still
  EXPECT_NEAR(per_step(0.0, -0.5), 0.0, 1e-12);  // moving away
  EXPECT_NEAR(per_step(180.0, 0.8), 0.0, 1e-12);
  EXPECT_NEAR(per_step(30.0, 0.3), 0.5, 1e-12);
  // Monotone where it matters: closer to straight ahead, or closing faster, is better.
  EXPECT_GT(per_step(5.0, 0.5), per_step(40.0, 0.5));
  EXPECT_GT(per_step(40.0, 0.5), per_step(100.0, 0.5));
  EXPECT_GT(per_step(20.0, 0.5), per_step(20.0, 0.2));
  EXPECT_GT(per_step(20.0, 0.2), per_step(20.0, 0.0));
  for (double a = 0.0; a <= 180.0; a += 7.5)
    for (double v = -1.5; v <= 1.5; v += 0.125) {
      const double y = per_step(a, v);
      EXPECT_GE(y, 0.0);
      EXPECT_LE(y, 1.0);
    }
}

TEST(BallPursuitFuzzy, ReachesEarnTheBonusAndTheirStepIsLeftOut) {
  auto f = fitness_function_registry().create("ball-pursuit-fuzzy", "f");
  EXPECT_EQ(f->objective_names(),
            (std::vector<std::string>{"mean_step_score", "balls_reached", "mean_abs_ball_angle_deg",
                                      "mean_ball_approach_mps"}));
  // Straight on at full speed, a reach (the distance jumps from ~0.97 m to 1.2 m), then the same
  // again: every scored step is worth 1 and the reach adds the default bonus of 0.5.
  const episode_score s = run(*f, {{0, 0.8}, {0, 0.8, true}, {0, 0.8}});
  EXPECT_NEAR(s.objectives[0], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.objectives[1], 1.0);
  EXPECT_NEAR(s.objectives[3], 0.8, 1e-9);
  EXPECT_NEAR(s.score, 1.0 + 0.5, 1e-12);
  auto g = fitness_function_registry().create(
      {{"id", "ball-pursuit-fuzzy"}, {"params", {{"reach_bonus", 3.0}}}}, "f");
  EXPECT_NEAR(run(*g, {{0, 0.8}, {0, 0.8, true}}).score, 1.0 + 3.0, 1e-12);
  // A file without the preset's variables is refused at the mapping.
  try {
    fitness_function_registry().create(
        {{"id", "ball-pursuit-fuzzy"}, {"params", {{"file", "configs/fuzzy/fitness_cruise.fll"}}}},
        "fitness");
    ADD_FAILURE() << "a system without the inputs was accepted";
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("fitness.params.inputs"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gnp::fitness

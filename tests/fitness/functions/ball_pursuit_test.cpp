#include "fitness/functions/ball_pursuit.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gnp::fitness {
namespace {

sim::observation at(double t, double angle, bool reached = false) {
  sim::observation o;
  o.time_s = t;
  o.ball_angle_deg = angle;
  o.events.ball_reached = reached;
  return o;
}

TEST(BallPursuit, ScoresBallsTimeAndAngle) {
  auto f = fitness_function_registry().create("ball-pursuit", "fitness");
  f->begin();
  const sim::command c;
  f->observe(at(0, 90), c, at(1, 90));
  f->observe(at(1, 90), c, at(2, -30, true));  // reached after 2 s
  f->observe(at(2, -30), c, at(3, 0));
  f->observe(at(3, 0), c, at(6, 0, true));  // reached 4 s after the respawn
  const episode_score s = f->finish();
  const double mean_angle = (90 + 30 + 0 + 0) / 4.0;
  EXPECT_DOUBLE_EQ(s.objectives[0], 2.0);
  EXPECT_DOUBLE_EQ(s.objectives[1], 3.0);
  EXPECT_DOUBLE_EQ(s.objectives[2], mean_angle);
  EXPECT_DOUBLE_EQ(s.score, 2.0 + (1.0 - mean_angle / 180.0) + (1.0 - 3.0 / 10.0));
  // begin() starts over; no reach gives no time term and an undefined time objective.
  f->begin();
  f->observe(at(0, 180), c, at(1, 180));
  const episode_score none = f->finish();
  EXPECT_DOUBLE_EQ(none.score, 0.0);
  EXPECT_TRUE(std::isnan(none.objectives[1]));
}

TEST(BallPursuit, WeightsComeFromTheParameters) {
  auto f = fitness_function_registry().create(
      {{"id", "ball-pursuit"}, {"params", {{"w_balls", 10.0}, {"w_angle", 0.0}}}}, "fitness");
  f->begin();
  f->observe(at(0, 10), {}, at(20, 10, true));
  EXPECT_DOUBLE_EQ(f->finish().score, 10.0);
  auto g = f->clone();
  g->begin();
  EXPECT_DOUBLE_EQ(g->finish().score, 0.0);
  EXPECT_THROW(fitness_function_registry().create(
                   {{"id", "ball-pursuit"}, {"params", {{"w_balls", -1.0}}}}, "fitness"),
               input_error);
}

}  // namespace
}  // namespace gnp::fitness

#include "time_near_ball.hpp"

#include <gtest/gtest.h>

namespace example {
namespace {

gnp::sim::observation at(double t, double ball_distance_m) {
  gnp::sim::observation o;
  o.time_s = t;
  o.ball_distance_m = ball_distance_m;
  return o;
}

TEST(TimeNearBall, ScoresTheFractionOfStepsNearTheBall) {
  auto f = gnp::fitness::fitness_function_registry().create(
      {{"id", "time-near-ball"}, {"params", {{"radius_m", 0.1}}}}, "fitness");
  f->begin();
  f->observe(at(0.0, 0.5), {}, at(0.5, 0.3));
  f->observe(at(0.5, 0.3), {}, at(1.0, 0.09));
  f->observe(at(1.0, 0.09), {}, at(1.5, 0.05));
  f->observe(at(1.5, 0.05), {}, at(2.0, 0.1));  // the radius itself is not near
  const gnp::fitness::episode_score s = f->finish();
  EXPECT_DOUBLE_EQ(s.score, 0.5);
  EXPECT_DOUBLE_EQ(s.objectives[0], 0.5);
  EXPECT_DOUBLE_EQ(s.objectives[1], 1.0);
}

}  // namespace
}  // namespace example

#include "rl/environments/environment.hpp"

#include <gtest/gtest.h>

#include "rl/environments/cliff_walking.hpp"
#include "rl/q_table.hpp"
#include "rl/td_control.hpp"

namespace gnp::rl {
namespace {

TEST(Environment, RunEpisodeCountsStepsAndReturnAndStopsAtTheCap) {
  const cliff_walking cliff;
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 1.0;
  sarsa l(cliff.states(), cliff.actions(), p);
  rng r(1);
  const auto capped = run_episode(cliff, l, r, 5);
  EXPECT_EQ(capped.steps, 5U);
  EXPECT_LE(capped.return_, -5.0);
  EXPECT_EQ(l.policy().episodes(), 1U);
  const auto full = run_episode(cliff, l, r, 1000000);
  EXPECT_TRUE(full.reached_terminal);
  EXPECT_GE(full.steps, 13U);
}

TEST(Environment, GreedyEpisodeFollowsTheTable) {
  const cliff_walking cliff;
  q_table q(cliff.states(), cliff.actions());
  // Up from the start, right along row 2, down into the goal.
  q(cliff.start(), move_up) = 1.0;
  for (int col = 0; col < 11; ++col)
    q(cliff_walking::index({2, col}), move_right) = 1.0;
  q(cliff_walking::index({2, 11}), move_down) = 1.0;
  rng r(2);
  const auto path = greedy_episode(cliff, q, r, 100);
  EXPECT_TRUE(path.reached_terminal);
  EXPECT_EQ(path.steps, 13U);
  EXPECT_EQ(path.return_, -13.0);
  q(cliff.start(), move_up) = 0.0;
  q(cliff.start(), move_down) = 1.0;  // bumps into the wall forever
  const auto stuck = greedy_episode(cliff, q, r, 100);
  EXPECT_FALSE(stuck.reached_terminal);
  EXPECT_EQ(stuck.steps, 100U);
}

}  // namespace
}  // namespace gnp::rl

#include "rl/environments/cliff_walking.hpp"

#include <gtest/gtest.h>

#include "tests/rl/environments/shortest_path.hpp"

namespace gnp::rl {
namespace {

using c = cliff_walking;

TEST(CliffWalking, CliffSendsBackToStartWithMinus100) {
  const cliff_walking cliff;
  rng r(0);
  EXPECT_EQ(cliff.states(), 48U);
  EXPECT_EQ(cliff.start(), c::index({3, 0}));
  const auto fall = cliff.step(cliff.start(), move_right, r);
  EXPECT_EQ(fall.reward, -100.0);
  EXPECT_EQ(fall.state, cliff.start());
  EXPECT_FALSE(fall.terminal);
  const auto fall2 = cliff.step(c::index({2, 5}), move_down, r);
  EXPECT_EQ(fall2.reward, -100.0);
  EXPECT_EQ(fall2.state, cliff.start());
  const auto up = cliff.step(cliff.start(), move_up, r);
  EXPECT_EQ(up.reward, -1.0);
  EXPECT_EQ(up.state, c::index({2, 0}));
  EXPECT_EQ(cliff.step(cliff.start(), move_down, r).state, cliff.start());
  EXPECT_FALSE(c::is_cliff({3, 0}));
  EXPECT_FALSE(c::is_cliff({3, 11}));
  EXPECT_TRUE(c::is_cliff({3, 10}));
}

TEST(CliffWalking, GoalIsTerminalAndOptimalPathTakes13Steps) {
  const cliff_walking cliff;
  rng r(0);
  const auto goal = cliff.step(c::index({2, 11}), move_down, r);
  EXPECT_TRUE(goal.terminal);
  EXPECT_EQ(goal.reward, -1.0);
  EXPECT_EQ(testing::shortest_path(cliff), c::optimal_steps);
}

}  // namespace
}  // namespace gnp::rl

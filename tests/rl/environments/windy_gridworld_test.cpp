#include "rl/environments/windy_gridworld.hpp"

#include <gtest/gtest.h>

#include "tests/rl/environments/shortest_path.hpp"

namespace gnp::rl {
namespace {

using w = windy_gridworld;

TEST(WindyGridworld, WindOfTheStartingColumnShiftsUp) {
  const windy_gridworld world;
  rng r(0);
  EXPECT_EQ(world.states(), 70U);
  EXPECT_EQ(world.start(), w::index({3, 0}));
  // Column 0 has no wind.
  EXPECT_EQ(world.step(w::index({3, 0}), move_right, r).state, w::index({3, 1}));
  // Column 3 has wind 1: moving right from (3, 3) ends in (2, 4).
  EXPECT_EQ(world.step(w::index({3, 3}), move_right, r).state, w::index({2, 4}));
  // The book's example: one cell right of the goal, "left" ends just above the goal.
  EXPECT_EQ(world.step(w::index({3, 8}), move_left, r).state, w::index({2, 7}));
  // Down against wind 1 stays put; wind 2 at the top is clamped.
  EXPECT_EQ(world.step(w::index({2, 4}), move_down, r).state, w::index({2, 4}));
  EXPECT_EQ(world.step(w::index({1, 6}), move_up, r).state, w::index({0, 6}));
  EXPECT_EQ(world.step(w::index({0, 0}), move_left, r).state, w::index({0, 0}));
  const auto out = world.step(w::index({3, 0}), move_up, r);
  EXPECT_EQ(out.reward, -1.0);
  EXPECT_FALSE(out.terminal);
}

TEST(WindyGridworld, GoalIsTerminalAndOptimalPathTakes15Steps) {
  const windy_gridworld world;
  rng r(0);
  // From (4, 7)... wind 2 in column 7 blows "up" from (5, 7) to the goal row: (5,7) up -> (2,7);
  // from (3, 8) wind 1 moving left reaches (2, 7); from (4, 8) left reaches (3, 7), the goal.
  EXPECT_TRUE(world.step(w::index({4, 8}), move_left, r).terminal);
  EXPECT_EQ(testing::shortest_path(world), w::optimal_steps);
}

}  // namespace
}  // namespace gnp::rl

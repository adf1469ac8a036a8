#include "rl/environments/grid_world.hpp"

#include <gtest/gtest.h>

namespace gnp::rl {
namespace {

TEST(GridWorld, MovesAndClamp) {
  EXPECT_EQ(grid_delta(move_up), (grid_cell{-1, 0}));
  EXPECT_EQ(grid_delta(move_right), (grid_cell{0, 1}));
  EXPECT_EQ(grid_delta(move_down), (grid_cell{1, 0}));
  EXPECT_EQ(grid_delta(move_left), (grid_cell{0, -1}));
  EXPECT_EQ(clamp_to(-2, 0, 6), 0);
  EXPECT_EQ(clamp_to(9, 0, 6), 6);
  EXPECT_EQ(clamp_to(3, 0, 6), 3);
}

}  // namespace
}  // namespace gnp::rl

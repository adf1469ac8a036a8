#pragma once
// Cliff walking, Example 6.6 (Sutton and Barto, 2nd ed.): 4 rows x 12 columns, start at the
// bottom left (row 3, col 0), goal at the bottom right (row 3, col 11), the cliff the cells
// between them on the bottom row. The four moves up/right/down/left, clamped to the grid.
// Reward -1 per step; stepping into the cliff gives -100 and sends the agent back to the start
// (the episode goes on). The optimal path runs along the cliff edge in 13 steps.

#include <cstddef>

#include "core/rng.hpp"
#include "rl/environments/environment.hpp"
#include "rl/environments/grid_world.hpp"

namespace gnp::rl {

class cliff_walking {
 public:
  static constexpr int rows = 4;
  static constexpr int cols = 12;
  static constexpr grid_cell start_cell = {3, 0};
  static constexpr grid_cell goal_cell = {3, 11};
  static constexpr std::size_t optimal_steps = 13;
  static constexpr double cliff_reward = -100.0;

  std::size_t states() const noexcept { return rows * cols; }
  std::size_t actions() const noexcept { return 4; }
  std::size_t start() const noexcept { return index(start_cell); }
  static constexpr std::size_t index(grid_cell c) noexcept {
    return static_cast<std::size_t>(c.row * cols + c.col);
  }
  static constexpr grid_cell cell(std::size_t s) noexcept {
    return {static_cast<int>(s) / cols, static_cast<int>(s) % cols};
  }
  static constexpr bool is_cliff(grid_cell c) noexcept {
    return c.row == rows - 1 && c.col > 0 && c.col < cols - 1;
  }

  step_result step(std::size_t s, std::size_t action, rng& /*unused*/) const noexcept {
    const grid_cell c = cell(s);
    const grid_cell d = grid_delta(action);
    const grid_cell n{clamp_to(c.row + d.row, 0, rows - 1), clamp_to(c.col + d.col, 0, cols - 1)};
    if (is_cliff(n)) return {start(), cliff_reward, false};
    return {index(n), -1.0, n == goal_cell};
  }
};

}  // namespace gnp::rl

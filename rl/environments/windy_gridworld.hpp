#pragma once
// The windy gridworld of Example 6.5 (Sutton and Barto, 2nd ed.): 7 rows x 10 columns, start
// (row 3, col 0), goal (row 3, col 7), the four moves up/right/down/left, and an upward wind
// per column (0 0 0 1 1 1 2 2 1 0) that shifts the result of a move by the strength of the wind
// in the column the move starts from; positions are clamped to the grid. Reward -1 per step
// until the goal. The shortest path takes 15 steps.

#include <array>
#include <cstddef>

#include "core/rng.hpp"
#include "rl/environments/environment.hpp"
#include "rl/environments/grid_world.hpp"

namespace gnp::rl {

class windy_gridworld {
 public:
  static constexpr int rows = 7;
  static constexpr int cols = 10;
  static constexpr std::array<int, cols> wind = {0, 0, 0, 1, 1, 1, 2, 2, 1, 0};
  static constexpr grid_cell start_cell = {3, 0};
  static constexpr grid_cell goal_cell = {3, 7};
  static constexpr std::size_t optimal_steps = 15;

  std::size_t states() const noexcept { return rows * cols; }
  std::size_t actions() const noexcept { return 4; }
  std::size_t start() const noexcept { return index(start_cell); }
  static constexpr std::size_t index(grid_cell c) noexcept {
    return static_cast<std::size_t>(c.row * cols + c.col);
  }
  static constexpr grid_cell cell(std::size_t s) noexcept {
    return {static_cast<int>(s) / cols, static_cast<int>(s) % cols};
  }

  step_result step(std::size_t s, std::size_t action, rng& /*unused*/) const noexcept {
    const grid_cell c = cell(s);
    const grid_cell d = grid_delta(action);
    const grid_cell n{clamp_to(c.row + d.row - wind[static_cast<std::size_t>(c.col)], 0, rows - 1),
                      clamp_to(c.col + d.col, 0, cols - 1)};
    return {index(n), -1.0, n == goal_cell};
  }
};

}  // namespace gnp::rl

#pragma once
// Cell indexing and the four moves shared by the windy gridworld and cliff walking.
//
// State index = row * cols + col, row 0 at the top. Actions: 0 up, 1 right, 2 down, 3 left.

#include <cstddef>

namespace gnp::rl {

enum grid_move : std::size_t { move_up = 0, move_right = 1, move_down = 2, move_left = 3 };

struct grid_cell {
  int row;
  int col;
  friend bool operator==(const grid_cell&, const grid_cell&) = default;
};

/// Row and column change of each move.
constexpr grid_cell grid_delta(std::size_t move) noexcept {
  constexpr grid_cell deltas[4] = {{-1, 0}, {0, 1}, {1, 0}, {0, -1}};
  return deltas[move];
}

constexpr int clamp_to(int v, int lo, int hi) noexcept {
  return v < lo ? lo : (v > hi ? hi : v);
}

}  // namespace gnp::rl

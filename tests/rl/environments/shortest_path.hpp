#pragma once
// Breadth-first search over a deterministic environment, to check the optimal path lengths the
// book gives (tests only).

#include <cstddef>
#include <queue>
#include <vector>

#include "core/rng.hpp"

namespace gnp::rl::testing {

template <class Env>
std::size_t shortest_path(const Env& env) {
  std::vector<std::size_t> dist(env.states(), ~std::size_t{0});
  std::queue<std::size_t> open;
  dist[env.start()] = 0;
  open.push(env.start());
  rng unused(0);
  while (!open.empty()) {
    const std::size_t s = open.front();
    open.pop();
    for (std::size_t a = 0; a < env.actions(); ++a) {
      const auto out = env.step(s, a, unused);
      if (out.terminal) return dist[s] + 1;
      if (dist[out.state] == ~std::size_t{0}) {
        dist[out.state] = dist[s] + 1;
        open.push(out.state);
      }
    }
  }
  return 0;
}

}  // namespace gnp::rl::testing

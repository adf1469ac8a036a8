#pragma once
// `mixed`: each start and each respawn comes from one of several scenarios, drawn by weight.
//
//   {"id": "mixed", "params": {"parts": [
//     {"scenario": {"id": "near-wall", "params": {"max_distance_m": 0.05}}, "weight": 1},
//     {"scenario": "random", "weight": 1}]}}
//
// A controller evolved on one kind of start is rewarded only for what that kind asks; a mix
// asks for several behaviours in one episode (a ball in the open, the next at a wall), which is
// what a graph that switches between trained nodes is for. Episode `i` draws its part from
// `rng::stream(seed, {i, tag("mixed")})` and then takes that part's start `i`; a respawn draws its
// part from the episode's respawn stream and then lets the part draw the ball from it.

#include <vector>

#include "sim/scenario.hpp"

namespace gnp::sim {

class mixed_scenario final : public scenario {
 public:
  struct part {
    scenario_ptr scenario;
    double weight = 1.0;
  };

  /// Throws `gnp::input_error` at `parts` when it is empty or no weight is positive.
  explicit mixed_scenario(std::vector<part> parts);

  start_state start(std::uint64_t seed, std::uint64_t episode_index) const override;
  ball_state respawn(gnp::rng& r, const robot_state& robot) const override;

 private:
  const scenario& pick(gnp::rng& r) const;

  std::vector<part> m_parts;
  std::vector<double> m_cumulative;  ///< running sums of the weights
};

}  // namespace gnp::sim

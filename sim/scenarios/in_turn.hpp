#pragma once
// `in-turn`: episode `i` is wholly one part's, the part `i mod n` of a list, its start and every
// respawn.
//
//   {"id": "in-turn", "params": {"parts": ["close-to-wall-1", "close-to-wall-2",
//                                          "close-to-wall-3", "close-to-wall-4"]}}
//
// `mixed` draws a part per start and per respawn, so a mix of the four walls seldom gives an
// episode whose every ball lies at one wall; that situation is where a controller pressed along a
// wall from ball to ball touches it. Taking the parts in turn makes it in every episode and gives
// each part an equal share of any run of n consecutive episodes. Episode `i` is exactly part
// `i mod n`'s episode `i`: same start, same respawns (the episode runner asks `for_episode`).

#include <vector>

#include "sim/scenario.hpp"

namespace gnp::sim {

class in_turn_scenario final : public scenario {
 public:
  /// Throws `gnp::input_error` at `parts` when it is empty.
  explicit in_turn_scenario(std::vector<scenario_ptr> parts);

  start_state start(std::uint64_t seed, std::uint64_t episode_index) const override;
  /// Outside an episode, where the episode is not known, the part is drawn from `r`.
  ball_state respawn(gnp::rng& r, const robot_state& robot) const override;
  const scenario& for_episode(std::uint64_t seed, std::uint64_t episode_index) const override;

 private:
  std::vector<scenario_ptr> m_parts;
};

}  // namespace gnp::sim

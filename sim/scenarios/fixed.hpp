#pragma once
// `fixed`: every episode starts from one given start (parameter `start`, the JSON of a start
// file, see scenario.hpp). Respawns are seeded, as in `random` with default margins.

#include "sim/scenario.hpp"
#include "sim/scenarios/placement.hpp"

namespace gnp::sim {

class fixed_scenario final : public scenario {
 public:
  /// `s` must have passed `validate_start`.
  fixed_scenario(const world_def& world, const start_state& s);

  start_state start(std::uint64_t, std::uint64_t) const override { return m_start; }
  ball_state respawn(gnp::rng& r, const robot_state& robot) const override {
    return m_place.ball(r, robot);
  }
  std::uint64_t distinct_starts() const override { return 1; }

 private:
  placement m_place;
  start_state m_start;
};

}  // namespace gnp::sim

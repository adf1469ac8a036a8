#pragma once
// `centre`: the ball at rest at the centre of the field; the robot at a uniform place and heading
// at least `margin_m` from the walls and `min_separation_m` from the ball. Respawns anywhere, as
// `random` does.

#include "sim/scenario.hpp"
#include "sim/scenarios/placement.hpp"

namespace gnp::sim {

class centre_scenario final : public scenario {
 public:
  centre_scenario(const world_def& world, double margin_m, double min_separation_m)
      : m_place(world, margin_m, min_separation_m) {}

  start_state start(std::uint64_t seed, std::uint64_t episode_index) const override;
  ball_state respawn(gnp::rng& r, const robot_state& robot) const override {
    return m_place.ball(r, robot);
  }

 private:
  placement m_place;
};

}  // namespace gnp::sim

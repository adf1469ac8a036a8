#pragma once
// `random`: robot and ball at uniform positions (the robot at a uniform heading), both at least
// `margin_m` from the walls and at least `min_separation_m` apart. Respawns likewise.

#include "sim/scenario.hpp"
#include "sim/scenarios/placement.hpp"

namespace gnp::sim {

class random_scenario final : public scenario {
 public:
  /// Throws `gnp::input_error` at `margin_m` or `min_separation_m` if nothing fits.
  random_scenario(const world_def& world, double margin_m, double min_separation_m)
      : m_place(world, margin_m, min_separation_m) {}

  start_state start(std::uint64_t seed, std::uint64_t episode_index) const override;
  ball_state respawn(gnp::rng& r, const robot_state& robot) const override {
    return m_place.ball(r, robot);
  }

 private:
  placement m_place;
};

}  // namespace gnp::sim

#pragma once
// `random`: seeded random wheel speeds, each pair uniform in [-max_speed_mps, max_speed_mps] and
// held for `hold_steps` control steps. Seeded per episode from
// `gnp::rng::stream(ctx.seed, {ctx.episode_index, gnp::tag("controller")})`.

#include <cstdint>

#include "core/rng.hpp"
#include "sim/controller.hpp"

namespace gnp::sim {

class random_controller final : public controller {
 public:
  /// `hold_steps` >= 1, `max_speed_mps` >= 0 (clamped to the wheel limit by the simulator).
  random_controller(std::uint64_t hold_steps, double max_speed_mps)
      : m_hold_steps(hold_steps), m_max_speed_mps(max_speed_mps) {}

  void reset(const episode_context& ctx) override;
  command act(const observation& obs) override;
  controller_ptr clone() const override { return std::make_unique<random_controller>(*this); }

 private:
  std::uint64_t m_hold_steps;
  double m_max_speed_mps;
  gnp::rng m_rng;
  std::uint64_t m_left_in_hold = 0;
  command m_current;
};

}  // namespace gnp::sim

#pragma once
// `test-set`: a fixed, held-out list of starts for reports. The list is generated once, when the
// scenario is built, by the `random` placement (default margins) from its own fixed seed, so it
// does not depend on the run seed: episode i starts from entry i mod count. Respawns are seeded
// from the run, as in `random`.

#include <vector>

#include "sim/scenario.hpp"
#include "sim/scenarios/placement.hpp"

namespace gnp::sim {

class test_set_scenario final : public scenario {
 public:
  /// The seed of the shipped list; changing it changes every report made with `test-set`.
  static constexpr std::uint64_t default_seed = 20240917;

  test_set_scenario(const world_def& world, std::uint64_t count, std::uint64_t list_seed);

  start_state start(std::uint64_t seed, std::uint64_t episode_index) const override;
  ball_state respawn(gnp::rng& r, const robot_state& robot) const override {
    return m_place.ball(r, robot);
  }
  std::uint64_t distinct_starts() const override { return m_starts.size(); }
  const std::vector<start_state>& starts() const noexcept { return m_starts; }

 private:
  placement m_place;
  std::vector<start_state> m_starts;
};

}  // namespace gnp::sim

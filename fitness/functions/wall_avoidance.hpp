#pragma once
// `wall-avoidance`: penalises touching walls and time spent close to them; score in [0, 1].
//
//   score = (1 - (w_close * f_close + w_contact * f_contact) / (w_close + w_contact))
//         / (1 + contact_penalty * contacts)
//
// over the N steps of the episode: f_close = steps ending with the robot body closer than
// `close_m` to a wall (wall_clearance_m < close_m, as sim/metrics' close_to_wall) / N,
// f_contact = steps with a robot-wall contact / N, contacts = contact onsets (a step with a
// contact after one without). 1 for an episode that keeps clear of the walls (or has no steps),
// lowered by every contact and by every step near a wall; never below 0. With both weights 0
// the first factor is 1.
// Objectives: wall_contacts, contact_fraction (f_contact), close_fraction (f_close); the
// fractions are NaN without steps.

#include <cstdint>

#include "fitness/fitness_function.hpp"

namespace gnp::fitness {

struct wall_avoidance_params {
  double close_m = 0.05;         ///< clearance under which a step counts as close, m
  double close_weight = 1.0;     ///< w_close >= 0
  double contact_weight = 1.0;   ///< w_contact >= 0
  double contact_penalty = 0.2;  ///< per contact onset, >= 0
};

class wall_avoidance final : public fitness_function {
 public:
  explicit wall_avoidance(wall_avoidance_params p) : m_p(p) {}

  std::vector<std::string> objective_names() const override {
    return {"wall_contacts", "contact_fraction", "close_fraction"};
  }
  void begin() override;
  void observe(const sim::observation& before, const sim::command& cmd,
               const sim::observation& after) noexcept override;
  episode_score finish() override;
  fitness_function_ptr clone() const override { return std::make_unique<wall_avoidance>(*this); }

 private:
  wall_avoidance_params m_p;
  std::uint64_t m_steps = 0;
  std::uint64_t m_close_steps = 0;
  std::uint64_t m_contact_steps = 0;
  std::uint64_t m_contacts = 0;
  bool m_in_contact = false;
};

}  // namespace gnp::fitness

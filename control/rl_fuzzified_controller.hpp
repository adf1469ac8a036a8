#pragma once
// `rl-fuzzified` (method 2a): Q-learning (rl/q_learning.hpp) on the crisp winning fuzzy state.
//
// The state is the rule of the partition made of every input's highest-membership term
// (fuzzy_partition::winner), e.g. the winning term NL .. PL of the angle to the ball (optionally
// crossed with the distance, with a partition file that has both inputs); the actions are the
// candidate actions of the file (action_set.hpp), each a discrete steering angle (and speed).
// In learning mode the action is chosen by the learner's policy and
//   Q(s, a) <- Q(s, a) + alpha [r + gamma max_a' Q(s', a') - Q(s, a)]
// after each step; in greedy mode it is argmax_a Q(s, a) (ties by the controller's stream).
// Terminal steps, randomness and parameters as in fuzzy_rl_controller.hpp; the default
// partition is configs/fuzzy/rl-pursuit.fll.
//
// Learned state (to_json / from_json): rl::tabular_learner::save(), i.e.
// {"params": learner_params, "q": q_table}.

#include <cstddef>
#include <cstdint>
#include <memory>

#include "control/action_set.hpp"
#include "control/fuzzy_partition.hpp"
#include "control/rl_controller_params.hpp"
#include "core/rng.hpp"
#include "rl/q_learning.hpp"
#include "sim/controller.hpp"

namespace gnp::control {

class rl_fuzzified_controller final : public sim::controller {
 public:
  explicit rl_fuzzified_controller(const rl_controller_params& p);

  void reset(const sim::episode_context& ctx) override;
  sim::command act(const sim::observation& obs) override;
  bool learns() const override { return m_mode == rl_mode::learning; }
  void learn(const sim::observation& next, double reward) override;
  void end_episode(const sim::observation& last) override;
  sim::controller_ptr clone() const override {
    return std::make_unique<rl_fuzzified_controller>(*this);
  }
  nlohmann::json to_json() const override { return m_q.save(); }
  /// Throws `gnp::input_error` at `state.…` for a table of another shape; unchanged on error.
  void from_json(const nlohmann::json& state) override { m_q.load(state, "state"); }

  rl_mode mode() const noexcept { return m_mode; }
  void set_mode(rl_mode m) noexcept { m_mode = m; }
  const rl::q_learning& learner() const noexcept { return m_q; }
  const fuzzy_partition& partition() const noexcept { return m_partition; }
  const action_set& actions() const noexcept { return *m_actions; }

 private:
  fuzzy_partition m_partition;
  std::shared_ptr<const action_set> m_actions;
  rl::q_learning m_q;
  gnp::rng m_rng;
  rl_mode m_mode;
  double m_speed_mps;
  std::size_t m_state = 0;
  std::size_t m_action = 0;
  bool m_cached = false;  ///< m_state is already the state of observation m_cached_step
  std::uint64_t m_cached_step = 0;
};

}  // namespace gnp::control

#pragma once
// `rl-fuzzified` (method 2a): Q-learning (rl/td_control.hpp) on the crisp winning fuzzy state.
//
// The state is the rule of the partition made of every input's highest-membership term
// (fuzzy_partition::winner), e.g. the winning term NL .. PL of the angle to the ball (optionally
// crossed with the distance, with a partition file that has both inputs); the actions are the
// candidate actions of the file (action_set.hpp), each a discrete steering angle (and speed).
// In learning mode the action is chosen by the learner's policy and
//   Q(s, a) <- Q(s, a) + alpha [r + gamma max_a' Q(s', a') - Q(s, a)]
// after each step; in greedy mode it is argmax_a Q(s, a) (ties by the controller's stream).
// Steps, terminal steps and randomness as in learning_controller.hpp; the default partition is
// configs/fuzzy/rl-pursuit.fll.
//
// Learned state (to_json / from_json): rl::tabular_learner::save(), i.e.
// {"params": learner_params, "q": q_table}.

#include <cstddef>

#include "control/learning_controller.hpp"
#include "control/rl_controller_params.hpp"
#include "rl/td_control.hpp"

namespace gnp::control {

class rl_fuzzified_controller final : public learning_controller<rl_fuzzified_controller> {
 public:
  explicit rl_fuzzified_controller(const rl_controller_params& p);

  nlohmann::json to_json() const override { return m_q.save(); }
  /// Throws `gnp::input_error` at `state.…` for a table of another shape; unchanged on error.
  void from_json(const nlohmann::json& state) override { m_q.load(state, "state"); }

  const rl::q_learning& learner() const noexcept { return m_q; }

 private:
  friend class learning_controller<rl_fuzzified_controller>;
  void encode_current(const sim::observation& obs) { m_state = m_partition.winner(obs); }
  sim::command choose(bool explore);
  void update(const sim::observation& next, double reward, bool terminal);
  void end_learning_episode() noexcept { m_q.end_episode(); }

  rl::q_learning m_q;
  std::size_t m_state = 0;
  std::size_t m_action = 0;
};

}  // namespace gnp::control

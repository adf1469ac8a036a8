#pragma once
// What the tabular control learners share: a q_table, a behaviour policy, alpha and gamma.
//
// A controller drives any of them the same way, one call each per control step (states and
// actions are indices; no call allocates, none is virtual):
//
//   std::size_t a = learner.select_action(s, rng);        // behaviour policy, counts a step
//   ... act, observe reward r and next state s2 ...
//   std::size_t a2 = learner.select_action(s2, rng);
//   learner.update(s, a, r, s2, a2);                       // or update_terminal(s, a, r)
//   s = s2; a = a2;
//   ... at the episode's end: learner.end_episode();       // clears traces, advances schedules
//
// `save` writes {"params": learner_params, "q": q_table}; `load` checks the table's shape
// against the learner's and throws gnp::input_error naming the field.

#include <cstddef>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/rng.hpp"
#include "rl/learner_params.hpp"
#include "rl/policy.hpp"
#include "rl/q_table.hpp"

namespace gnp::rl {

class tabular_learner {
 public:
  /// Throws gnp::input_error naming the bad parameter.
  tabular_learner(std::size_t states, std::size_t actions, const learner_params& params);

  std::size_t select_action(std::size_t s, rng& r) noexcept {
    return m_params.policy.select(m_q.row(s), r);
  }
  /// argmax_a Q(s, a), ties broken by `r`; does not count a step.
  std::size_t greedy_action(std::size_t s, rng& r) const noexcept {
    return rl::greedy_action(m_q.row(s), r);
  }

  const q_table& q() const noexcept { return m_q; }
  q_table& q() noexcept { return m_q; }
  const rl::policy& policy() const noexcept { return m_params.policy; }
  rl::policy& policy() noexcept { return m_params.policy; }
  const learner_params& params() const noexcept { return m_params; }
  double alpha() const noexcept { return m_params.alpha; }
  double gamma() const noexcept { return m_params.gamma; }

  nlohmann::json save() const;
  /// Replaces params and table from `save`'s output; the learner is unchanged on error.
  void load(const nlohmann::json& j, const std::string& path = "");

 protected:
  q_table m_q;
  learner_params m_params;
};

}  // namespace gnp::rl

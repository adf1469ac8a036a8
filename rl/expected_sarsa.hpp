#pragma once
// Expected Sarsa (Sutton and Barto, 2nd ed., 6.6), with the behaviour policy as target policy:
//
//   Q(S, A) <- Q(S, A) + alpha [R + gamma sum_a pi(a | S') Q(S', a) - Q(S, A)]
//   Q(S, A) <- Q(S, A) + alpha [R - Q(S, A)]                      when S' is terminal
//
// pi is the learner's policy with its current epsilon or temperature (policy::expectation).
// The five-argument `update` ignores A' (tabular_learner.hpp's per-step protocol).

#include "rl/tabular_learner.hpp"

namespace gnp::rl {

class expected_sarsa : public tabular_learner {
 public:
  using tabular_learner::tabular_learner;

  void update(std::size_t s, std::size_t a, double reward, std::size_t s2) noexcept {
    double& q = m_q(s, a);
    q += m_params.alpha * (reward + m_params.gamma * m_params.policy.expectation(m_q.row(s2)) - q);
  }
  void update(std::size_t s, std::size_t a, double reward, std::size_t s2,
              std::size_t /*a2*/) noexcept {
    update(s, a, reward, s2);
  }
  void update_terminal(std::size_t s, std::size_t a, double reward) noexcept {
    double& q = m_q(s, a);
    q += m_params.alpha * (reward - q);
  }
  void end_episode() noexcept { m_params.policy.end_episode(); }
};

}  // namespace gnp::rl

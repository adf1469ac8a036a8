#pragma once
// Sarsa, on-policy TD control (Sutton and Barto, 2nd ed., 6.4):
//
//   Q(S, A) <- Q(S, A) + alpha [R + gamma Q(S', A') - Q(S, A)]
//   Q(S, A) <- Q(S, A) + alpha [R - Q(S, A)]                      when S' is terminal
//
// A' is the action the behaviour policy chose in S' (and will take). See tabular_learner.hpp
// for the per-step protocol.

#include "rl/tabular_learner.hpp"

namespace gnp::rl {

class sarsa : public tabular_learner {
 public:
  using tabular_learner::tabular_learner;

  void update(std::size_t s, std::size_t a, double reward, std::size_t s2,
              std::size_t a2) noexcept {
    double& q = m_q(s, a);
    q += m_params.alpha * (reward + m_params.gamma * m_q(s2, a2) - q);
  }
  void update_terminal(std::size_t s, std::size_t a, double reward) noexcept {
    double& q = m_q(s, a);
    q += m_params.alpha * (reward - q);
  }
  void end_episode() noexcept { m_params.policy.end_episode(); }
};

}  // namespace gnp::rl

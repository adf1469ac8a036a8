#pragma once
// Q-learning, off-policy TD control (Sutton and Barto, 2nd ed., 6.5):
//
//   Q(S, A) <- Q(S, A) + alpha [R + gamma max_a Q(S', a) - Q(S, A)]
//   Q(S, A) <- Q(S, A) + alpha [R - Q(S, A)]                      when S' is terminal
//
// The five-argument `update` takes (and ignores) A' so every control learner has the same
// per-step protocol (tabular_learner.hpp).

#include "rl/tabular_learner.hpp"

namespace gnp::rl {

class q_learning : public tabular_learner {
 public:
  using tabular_learner::tabular_learner;

  void update(std::size_t s, std::size_t a, double reward, std::size_t s2) noexcept {
    double& q = m_q(s, a);
    q += m_params.alpha * (reward + m_params.gamma * m_q.max(s2) - q);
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

#pragma once
// Sarsa(lambda) with accumulating or replacing traces (Sutton and Barto, 2nd ed., 12.7, the
// tabular case):
//
//   delta = R + gamma Q(S', A') - Q(S, A)       (R - Q(S, A) when S' is terminal)
//   e(S, A) <- e(S, A) + 1   (accumulating)    or    e(S, A) <- 1   (replacing)
//   for all (s, a):  Q(s, a) += alpha delta e(s, a);  e(s, a) *= gamma lambda
//
// Traces are cleared at a terminal transition and by end_episode. The sweep touches live traces
// only (eligibility_traces.hpp); lambda = 0 is exactly one-step Sarsa.

#include "rl/eligibility_traces.hpp"
#include "rl/tabular_learner.hpp"

namespace gnp::rl {

class sarsa_lambda : public tabular_learner {
 public:
  sarsa_lambda(std::size_t states, std::size_t actions, const learner_params& params)
      : tabular_learner(states, actions, params),
        m_e(states * actions, params.traces, params.trace_cutoff) {}

  void update(std::size_t s, std::size_t a, double reward, std::size_t s2,
              std::size_t a2) noexcept {
    const double delta = reward + m_params.gamma * m_q(s2, a2) - m_q(s, a);
    m_e.visit(m_q.index(s, a));
    m_e.apply(m_q.values(), m_params.alpha * delta, m_params.gamma * m_params.lambda);
  }
  void update_terminal(std::size_t s, std::size_t a, double reward) noexcept {
    const double delta = reward - m_q(s, a);
    m_e.visit(m_q.index(s, a));
    m_e.add_to(m_q.values(), m_params.alpha * delta);
    m_e.clear();
  }
  void end_episode() noexcept {
    m_e.clear();
    m_params.policy.end_episode();
  }

  const eligibility_traces& traces() const noexcept { return m_e; }
  /// As tabular_learner::load; also rebuilds (and clears) the traces.
  void load(const nlohmann::json& j, const std::string& path = "") {
    tabular_learner::load(j, path);
    m_e = eligibility_traces(m_q.size(), m_params.traces, m_params.trace_cutoff);
  }

 private:
  eligibility_traces m_e;
};

}  // namespace gnp::rl

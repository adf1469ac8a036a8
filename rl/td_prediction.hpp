#pragma once
// TD prediction of state values V(s) under a fixed behaviour (Sutton and Barto, 2nd ed., 6.1
// and 12.2): TD(0) and TD(lambda) with eligibility traces (backward view).
//
//   TD(0):       V(S) <- V(S) + alpha_S [R + gamma V(S') - V(S)],   V(terminal) = 0
//   TD(lambda):  delta = R + gamma V(S') - V(S);  e(S) <- e(S) + 1 (accumulating) or 1
//                (replacing);  for all s: V(s) += alpha delta e(s), e(s) *= gamma lambda
//
// alpha_S is a constant alpha, or 1/n(S) with n(S) the number of updates of S so far, this one
// included (`step_size::sample_average`). States are indices in [0, states). The caller reports
// each transition; `update_terminal` ends an episode (and clears TD(lambda)'s traces).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rl/eligibility_traces.hpp"
#include "rl/q_table.hpp"

namespace gnp::rl {

enum class step_size { constant, sample_average };

class td0 {
 public:
  /// Throws gnp::input_error for alpha outside (0, 1] (constant step size) or gamma outside
  /// [0, 1].
  td0(std::size_t states, double alpha, double gamma, double initial = 0.0,
      step_size rule = step_size::constant);
  /// The 1/n step size.
  static td0 sample_average(std::size_t states, double gamma, double initial = 0.0) {
    return td0(states, 1.0, gamma, initial, step_size::sample_average);
  }

  void update(std::size_t s, double reward, std::size_t next) noexcept {
    m_v[s] += rate(s) * (reward + m_gamma * m_v[next] - m_v[s]);
  }
  void update_terminal(std::size_t s, double reward) noexcept {
    m_v[s] += rate(s) * (reward - m_v[s]);
  }

  const value_table& values() const noexcept { return m_v; }
  value_table& values() noexcept { return m_v; }
  /// n(s): how many updates state s has had.
  std::uint64_t visits(std::size_t s) const noexcept { return m_visits[s]; }

 private:
  double rate(std::size_t s) noexcept {
    ++m_visits[s];
    return m_rule == step_size::constant ? m_alpha : 1.0 / static_cast<double>(m_visits[s]);
  }

  value_table m_v;
  std::vector<std::uint64_t> m_visits;
  double m_alpha;
  double m_gamma;
  step_size m_rule;
};

class td_lambda {
 public:
  /// Throws gnp::input_error for alpha outside (0, 1], gamma or lambda outside [0, 1].
  td_lambda(std::size_t states, double alpha, double gamma, double lambda,
            trace_kind kind = trace_kind::accumulating, double initial = 0.0);

  void update(std::size_t s, double reward, std::size_t next) noexcept {
    const double delta = reward + m_gamma * m_v[next] - m_v[s];
    m_e.visit(s);
    m_e.apply(m_v.values(), m_alpha * delta, m_gamma * m_lambda);
  }
  /// The last transition of an episode; clears the traces.
  void update_terminal(std::size_t s, double reward) noexcept {
    const double delta = reward - m_v[s];
    m_e.visit(s);
    m_e.add_to(m_v.values(), m_alpha * delta);
    m_e.clear();
  }
  /// Clears the traces (an episode cut short without a terminal transition).
  void end_episode() noexcept { m_e.clear(); }

  const value_table& values() const noexcept { return m_v; }
  value_table& values() noexcept { return m_v; }
  const eligibility_traces& traces() const noexcept { return m_e; }

 private:
  value_table m_v;
  eligibility_traces m_e;
  double m_alpha;
  double m_gamma;
  double m_lambda;
};

/// Root-mean-square difference between `v` and `truth` over all states.
double rms_error(const value_table& v, const std::vector<double>& truth);

}  // namespace gnp::rl

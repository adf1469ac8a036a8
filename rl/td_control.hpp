#pragma once
// One TD control learner for Sarsa, Q-learning, Expected Sarsa and their lambda forms (Sutton
// and Barto, 2nd ed., 6.4-6.6, 12.7, 12.10), parameterised by the value it bootstraps from and
// by what its eligibility traces do:
//
//   delta = R + gamma * B - Q(S, A)               (R - Q(S, A) when S' is terminal)
//
//   target B:   sarsa_target     Q(S', A'), A' the action the behaviour policy took in S'
//               greedy_target    max_a Q(S', a)
//               expected_target  sum_a pi(a | S') Q(S', a), pi the learner's policy now
//
//   traces:     none       Q(S, A) += alpha delta                          (one-step methods)
//               decaying   e(S, A) += 1 (accumulating) or = 1 (replacing);
//                          for all (s, a): Q(s, a) += alpha delta e(s, a); e *= gamma lambda
//               watkins    as decaying while A' is greedy (ties count as greedy, judged against
//                          Q before this update); after an exploratory A' the traces are cut:
//                          Q += alpha delta e, then e <- 0                    (Watkins's Q(lambda))
//
// A terminal transition applies alpha (R - Q(S, A)) through the traces (when there are any) and
// clears them; end_episode clears them too. lambda = 0 with decaying traces is exactly the
// one-step method. The shipped learners are the aliases at the end of this file.
//
// `td_update` is the update itself over flat values and indices, so that values not held in a
// q_table (GNP-RL's sub-node Q-values, evo/gnp_program.hpp) learn by the same code.

#include <cstddef>
#include <span>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rl/eligibility_traces.hpp"
#include "rl/learner_params.hpp"
#include "rl/policy.hpp"
#include "rl/q_table.hpp"
#include "rl/tabular_learner.hpp"

namespace gnp::rl {

enum class trace_rule { none, decaying, watkins };

/// The TD update on values indexed flat; `params` is read at every call, so a learner whose
/// parameters are reloaded needs no new td_update unless the table's size changes.
class td_update {
 public:
  td_update() = default;
  /// Traces over `size` indices (none are allocated for trace_rule::none).
  td_update(std::size_t size, const learner_params& params, trace_rule rule)
      : m_rule(rule),
        m_e(rule == trace_rule::none ? 0 : size, params.traces, params.trace_cutoff) {}

  /// delta = reward + gamma * bootstrap - v[i]; `greedy` is whether the next action is greedy
  /// (it matters to watkins only).
  void step(std::span<double> v, std::size_t i, double reward, double bootstrap,
            const learner_params& p, bool greedy = true) noexcept {
    const double delta = reward + p.gamma * bootstrap - v[i];
    if (m_rule == trace_rule::none) {
      v[i] += p.alpha * delta;
      return;
    }
    m_e.visit(i);
    if (m_rule == trace_rule::decaying || greedy) {
      m_e.apply(v, p.alpha * delta, p.gamma * p.lambda);
    } else {
      m_e.add_to(v, p.alpha * delta);
      m_e.clear();
    }
  }
  void terminal(std::span<double> v, std::size_t i, double reward,
                const learner_params& p) noexcept {
    const double delta = reward - v[i];
    if (m_rule == trace_rule::none) {
      v[i] += p.alpha * delta;
      return;
    }
    m_e.visit(i);
    m_e.add_to(v, p.alpha * delta);
    m_e.clear();
  }
  void clear() noexcept {
    if (m_rule != trace_rule::none) m_e.clear();
  }

  trace_rule rule() const noexcept { return m_rule; }
  const eligibility_traces& traces() const noexcept { return m_e; }

 private:
  trace_rule m_rule = trace_rule::none;
  eligibility_traces m_e;
};

struct sarsa_target {
  static constexpr bool uses_next_action = true;
  static double value(const q_table& q, const policy&, std::size_t s2, std::size_t a2) noexcept {
    return q(s2, a2);
  }
};
struct greedy_target {
  static constexpr bool uses_next_action = false;
  static double value(const q_table& q, const policy&, std::size_t s2, std::size_t) noexcept {
    return q.max(s2);
  }
};
struct expected_target {
  static constexpr bool uses_next_action = false;
  static double value(const q_table& q, const policy& pi, std::size_t s2, std::size_t) noexcept {
    return pi.expectation(q.row(s2));
  }
};

/// The per-step protocol of tabular_learner.hpp. A learner whose target ignores A' and whose
/// traces are not Watkins's also takes the four-argument `update(s, a, r, s2)`.
template <class Target, trace_rule Rule>
class td_control : public tabular_learner {
 public:
  td_control(std::size_t states, std::size_t actions, const learner_params& params)
      : tabular_learner(states, actions, params), m_td(m_q.size(), m_params, Rule) {}

  void update(std::size_t s, std::size_t a, double reward, std::size_t s2,
              std::size_t a2) noexcept {
    const double b = Target::value(m_q, m_params.policy, s2, a2);
    bool greedy = true;
    if constexpr (Rule == trace_rule::watkins) greedy = m_q(s2, a2) == m_q.max(s2);
    m_td.step(m_q.values(), m_q.index(s, a), reward, b, m_params, greedy);
  }
  void update(std::size_t s, std::size_t a, double reward, std::size_t s2) noexcept
      requires(!Target::uses_next_action && Rule != trace_rule::watkins) {
    m_td.step(m_q.values(), m_q.index(s, a), reward, Target::value(m_q, m_params.policy, s2, 0),
              m_params);
  }
  void update_terminal(std::size_t s, std::size_t a, double reward) noexcept {
    m_td.terminal(m_q.values(), m_q.index(s, a), reward, m_params);
  }
  void end_episode() noexcept {
    m_td.clear();
    m_params.policy.end_episode();
  }

  const eligibility_traces& traces() const noexcept requires(Rule != trace_rule::none) {
    return m_td.traces();
  }
  /// As tabular_learner::load; also rebuilds (and clears) the traces.
  void load(const nlohmann::json& j, const std::string& path = "") {
    tabular_learner::load(j, path);
    m_td = td_update(m_q.size(), m_params, Rule);
  }

 private:
  td_update m_td;
};

using sarsa = td_control<sarsa_target, trace_rule::none>;
using q_learning = td_control<greedy_target, trace_rule::none>;
using expected_sarsa = td_control<expected_target, trace_rule::none>;
using sarsa_lambda = td_control<sarsa_target, trace_rule::decaying>;
using q_lambda = td_control<greedy_target, trace_rule::watkins>;
using expected_sarsa_lambda = td_control<expected_target, trace_rule::decaying>;

}  // namespace gnp::rl

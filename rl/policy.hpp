#pragma once
// Action selection over one state's action values: greedy, epsilon-greedy and softmax
// (Boltzmann), each with ties broken uniformly at random by the gnp::rng stream given, never by
// index order. None allocates.
//
//   greedy:          argmax_a q[a]; among k tied maxima each is chosen with probability 1/k
//   epsilon-greedy:  with probability epsilon a uniformly random action (any of the n, the greedy
//                    ones included), otherwise greedy:
//                    pi(a) = epsilon / n + (1 - epsilon) / k   for the k greedy actions,
//                    pi(a) = epsilon / n                      for the others
//   softmax:         pi(a) = exp((q[a] - max q) / tau) / sum_b exp((q[b] - max q) / tau), tau > 0;
//                    tau = 0 is the greedy limit
//
// Draws per call, part of the determinism contract: greedy draws one bounded integer only when
// there is a tie; epsilon-greedy draws one uniform, then one bounded integer when exploring or
// tied; softmax draws one uniform.
//
// `policy` bundles one of these rules with an epsilon_schedule (epsilon, or the softmax
// temperature) and the counter the schedule reads, so a learner selects with one call.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/rng.hpp"
#include "rl/epsilon_schedule.hpp"

namespace gnp::rl {

/// The greedy action; `q` must not be empty.
std::size_t greedy_action(std::span<const double> q, rng& r) noexcept;
/// True when q[a] equals max q (ties count as greedy).
bool is_greedy(std::span<const double> q, std::size_t a) noexcept;

std::size_t epsilon_greedy_action(std::span<const double> q, double epsilon, rng& r) noexcept;
/// pi(a) for every a into `out` (same size as `q`).
void epsilon_greedy_probabilities(std::span<const double> q, double epsilon,
                                  std::span<double> out) noexcept;
/// sum_a pi(a) q[a] = epsilon * mean(q) + (1 - epsilon) * max(q).
double epsilon_greedy_expectation(std::span<const double> q, double epsilon) noexcept;

std::size_t softmax_action(std::span<const double> q, double temperature, rng& r) noexcept;
void softmax_probabilities(std::span<const double> q, double temperature,
                           std::span<double> out) noexcept;
/// sum_a pi(a) q[a].
double softmax_expectation(std::span<const double> q, double temperature) noexcept;

enum class policy_kind { epsilon_greedy, softmax };
/// What advances the schedule's counter: every `select` call, or every `end_episode` call.
enum class decay_unit { step, episode };

std::string to_string(policy_kind k);
std::string to_string(decay_unit u);

/// A selection rule with its schedule. Copyable value type; one thread at a time.
///
/// JSON: {"kind": "epsilon_greedy"|"softmax", "schedule": {...epsilon_schedule...},
///        "decay_per": "step"|"episode", "steps": 0, "episodes": 0}
/// (`steps` and `episodes` are the counters, saved so a learner resumes exactly; optional.)
class policy {
 public:
  /// Epsilon-greedy with constant epsilon 0.1.
  policy() = default;
  policy(policy_kind kind, epsilon_schedule schedule, decay_unit unit = decay_unit::episode);

  static policy epsilon_greedy(double epsilon) {
    return policy(policy_kind::epsilon_greedy, epsilon_schedule::constant(epsilon));
  }
  static policy softmax(double temperature) {
    return policy(policy_kind::softmax, epsilon_schedule::constant(temperature));
  }

  /// The action for the values `q` of the current state; counts one step.
  std::size_t select(std::span<const double> q, rng& r) noexcept {
    const std::size_t a = choose(q, r);
    count_step();
    return a;
  }
  /// The action for `q` without counting a step (fuzzy Q-learning chooses once per rule but
  /// counts once per control step).
  std::size_t choose(std::span<const double> q, rng& r) const noexcept {
    return m_kind == policy_kind::epsilon_greedy ? epsilon_greedy_action(q, m_param, r)
                                                 : softmax_action(q, m_param, r);
  }
  void count_step() noexcept {
    ++m_steps;
    if (m_unit == decay_unit::step) refresh();
  }
  /// pi(a | q) under the current parameter.
  void probabilities(std::span<const double> q, std::span<double> out) const noexcept;
  /// sum_a pi(a | q) q[a], the Expected Sarsa target's expectation.
  double expectation(std::span<const double> q) const noexcept {
    return m_kind == policy_kind::epsilon_greedy ? epsilon_greedy_expectation(q, m_param)
                                                 : softmax_expectation(q, m_param);
  }
  void end_episode() noexcept {
    ++m_episodes;
    if (m_unit == decay_unit::episode) refresh();
  }

  /// The current epsilon (epsilon-greedy) or temperature (softmax).
  double parameter() const noexcept { return m_param; }
  policy_kind kind() const noexcept { return m_kind; }
  decay_unit unit() const noexcept { return m_unit; }
  const epsilon_schedule& schedule() const noexcept { return m_schedule; }
  std::uint64_t steps() const noexcept { return m_steps; }
  std::uint64_t episodes() const noexcept { return m_episodes; }
  /// Sets both counters (e.g. when resuming) and recomputes the parameter.
  void set_counters(std::uint64_t steps, std::uint64_t episodes) noexcept;

  /// Throws gnp::input_error naming `path.key`.
  static policy parse(const nlohmann::json& j, const std::string& path = "");

  friend bool operator==(const policy&, const policy&) = default;

 private:
  void refresh() noexcept {
    m_param = m_schedule.value(m_unit == decay_unit::step ? m_steps : m_episodes);
  }

  policy_kind m_kind = policy_kind::epsilon_greedy;
  epsilon_schedule m_schedule;
  decay_unit m_unit = decay_unit::episode;
  std::uint64_t m_steps = 0;
  std::uint64_t m_episodes = 0;
  double m_param = 0.1;
};

void to_json(nlohmann::json& j, const policy& p);
void from_json(const nlohmann::json& j, policy& p);

}  // namespace gnp::rl

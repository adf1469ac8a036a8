#pragma once
// Fuzzy-RL controllers (methods 2b and 4): fuzzy Q-learning (rl/fuzzy_q_learning.hpp) over the
// fuzzy partition of an FLL file.
//
// Each step the rules of the partition fire with strengths w_i(obs) (product of the input
// memberships, fuzzy_partition.hpp); every firing rule picks one of the candidate actions of
// the file (action_set.hpp), greedily or, in learning mode, by the learner's policy; the command
// is the firing-weighted action:
//
//   steering = sum_i phi_i steering[o_i]      (degrees per step, phi_i = w_i / sum_k w_k)
//   speed    = sum_i phi_i speed[o_i]         (m/s; the fixed `speed_mps` without speed actions)
//
// With speed actions, `consequents` says how a rule's candidates are formed:
//   joint       every (steering, speed) pair is one candidate with one q-value (the default);
//   per_output  each rule holds two consequents, one over the steering values and one over the
//               speed values, each with its own q-values, both updated with the same reward and
//               TD rule (two fuzzy Q-learners over the same firing strengths). A rule with S
//               steering and V speed values then learns S + V q-values instead of S x V, and
//               every visit updates a speed value, where the joint set spreads the visits of a
//               rule over S x V candidates and leaves most speed levels all but unvisited (why
//               joint speed levels learn poorly: docs/controllers.md).
//
// In learning mode `learn(next, r)` performs the fuzzy Q-learning update with the strengths of
// `next`, which are kept for the next `act` (so each observation is fuzzified once); terminal
// steps and randomness as in learning_controller.hpp.
//
// Registered ids (parameters in rl_controller_params.hpp), differing in their partition file:
//   fuzzy-rl        configs/fuzzy/rl-pursuit.fll   ball pursuit: angle to the ball (7 terms)
//   fuzzy-rl-avoid  configs/fuzzy/rl-avoid.fll     wall avoidance: nearest wall angle, distance
//   fuzzy-rl-multi  configs/fuzzy/rl-multi.fll     pursuit with wall avoidance (method 4): ball
//                                                  angle (7 terms), wall angle, wall distance
//
// Learned state (to_json / from_json): rl::fuzzy_q_learning::save(), i.e.
// {"params": learner_params, "table": fuzzy_q_table}; with per-output consequents
// {"steering": <that of the steering learner>, "speed": <that of the speed learner>}.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "control/learning_controller.hpp"
#include "control/rl_controller_params.hpp"
#include "rl/fuzzy_q_learning.hpp"

namespace gnp::control {

class fuzzy_rl_controller final : public learning_controller<fuzzy_rl_controller> {
 public:
  enum class consequents { joint, per_output };

  /// Every rule starts with the learner's initial_q for every candidate action. Throws
  /// `gnp::input_error` at `consequents` for per-output consequents without speed actions.
  explicit fuzzy_rl_controller(const rl_controller_params& p,
                               consequents kind = consequents::joint);

  nlohmann::json to_json() const override;
  /// Throws `gnp::input_error` at `state.…` for a table of another shape; unchanged on error.
  void from_json(const nlohmann::json& state) override;
  /// The strongest firing rule of the last `act` and its chosen action, e.g. `rule ball_angle
  /// is PS (phi 0.73) chose steering PL1; 2 rules fire`; empty before any `act`.
  std::string describe_last_action() const override;

  /// The learner of the joint actions, or of the steering consequents with per-output ones.
  const rl::fuzzy_q_learning& learner() const noexcept { return m_fql; }
  /// The learner of the speed consequents; null unless per-output.
  const rl::fuzzy_q_learning* speed_learner() const noexcept {
    return m_speed ? &*m_speed : nullptr;
  }

 private:
  friend class learning_controller<fuzzy_rl_controller>;
  void encode_current(const sim::observation& obs);
  sim::command choose(bool explore);
  void update(const sim::observation& next, double reward, bool terminal);
  void end_learning_episode();

  rl::fuzzy_q_learning m_fql;
  std::optional<rl::fuzzy_q_learning> m_speed;
  std::vector<double> m_firing;
  std::vector<double> m_next_firing;
  std::vector<std::size_t> m_active;  ///< the rules of m_firing that fire, ascending
  std::vector<std::size_t> m_next_active;
};

}  // namespace gnp::control

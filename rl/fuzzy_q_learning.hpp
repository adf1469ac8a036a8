#pragma once
// Fuzzy Q-learning (Glorennec and Jouffe, 1997): a fuzzy rule base whose rules each hold a set
// of candidate actions with one q-value per (rule, candidate). It takes the rules' firing
// strengths as input, so it is independent of how they are computed (fuzzy/ does that).
//
// With w_i(x) >= 0 the firing strength of rule i in state x and phi_i = w_i / sum_k w_k:
//
//   select:   each firing rule i (phi_i > 0) picks a candidate o_i by the policy over q[i][.]
//             (epsilon-greedy or softmax, ties broken at random); rules with phi_i = 0 pick
//             nothing and draw nothing.
//             inferred action  U(x)    = sum_i phi_i(x) a[i][o_i]     (per output dimension)
//             its value        Q(x, U) = sum_i phi_i(x) q[i][o_i]
//   update:   V(x')   = sum_i phi_i(x') max_j q[i][j]                  (0 when x' is terminal)
//             delta   = r + gamma V(x') - Q(x, U)
//             e[i][o_i] <- e[i][o_i] + phi_i(x)  (accumulating)  or  phi_i(x)  (replacing)
//             for all (i, j):  q[i][j] += (alpha delta) e[i][j];  e[i][j] *= gamma lambda
//
// With lambda = 0 (the default) this is the one-step rule q[i][o_i] += (alpha delta) phi_i(x).
// Traces are cleared at a terminal update and by end_episode.
//
// Per control step (no allocation, no virtual call):
//
//   auto u = fql.select(firing, rng);   // span of `outputs()` doubles, valid until next select
//   ... act with u, observe reward r and the next firing strengths ...
//   fql.update(r, next_firing);          // or fql.update_terminal(r)
//
// JSON of the table (fuzzy_q_table):
//   {"format": "gnp.fuzzy_q_table", "version": 1, "rules": 2, "actions": 3, "outputs": 1,
//    "q": [[0, 0, 0], [0, 0, 0]],
//    "action_values": [[-30, 0, 30], [-30, 0, 30]]}
// action_values[i][j] is a number when outputs = 1, else an array of `outputs` numbers.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/rng.hpp"
#include "rl/eligibility_traces.hpp"
#include "rl/learner_params.hpp"
#include "rl/q_table.hpp"

namespace gnp::rl {

/// q-values and candidate action values of a fuzzy rule base.
struct fuzzy_q_table {
  q_table q;                          ///< rules x actions
  std::size_t outputs = 1;            ///< dimensions of an action
  std::vector<double> action_values;  ///< rules x actions x outputs, row-major

  std::size_t rules() const noexcept { return q.states(); }
  std::size_t actions() const noexcept { return q.actions(); }
  const double* action(std::size_t rule, std::size_t j) const noexcept {
    return action_values.data() + (rule * q.actions() + j) * outputs;
  }

  /// Throws gnp::input_error naming the field (prefixed by `path`).
  static fuzzy_q_table parse(const nlohmann::json& j, const std::string& path = "");
  friend bool operator==(const fuzzy_q_table&, const fuzzy_q_table&) = default;
};

void to_json(nlohmann::json& j, const fuzzy_q_table& t);
void from_json(const nlohmann::json& j, fuzzy_q_table& t);

class fuzzy_q_learning {
 public:
  /// Every rule has the same one-dimensional candidates `candidates`. Throws gnp::input_error
  /// for bad params, std::invalid_argument for zero rules or no candidates.
  fuzzy_q_learning(std::size_t rules, const std::vector<double>& candidates,
                   const learner_params& params);
  /// Per-rule, multi-dimensional candidates: `action_values` has rules x actions x outputs
  /// values, row-major.
  fuzzy_q_learning(std::size_t rules, std::size_t actions, std::size_t outputs,
                   std::vector<double> action_values, const learner_params& params);

  /// Normalises `firing` (size rules(); entries finite and >= 0, not all 0, else
  /// std::invalid_argument), chooses each firing rule's candidate and returns the inferred
  /// action U(x). Counts one policy step.
  std::span<const double> select(std::span<const double> firing, rng& r);
  /// As select, but every rule picks its greedy candidate (ties by `r`) and nothing is
  /// recorded for learning; for evaluating a trained table.
  std::span<const double> greedy(std::span<const double> firing, rng& r);
  /// select and greedy given also `active`, the rules with a positive strength in ascending
  /// order (every other entry of `firing` is 0), so that only those are visited: the same
  /// results as the forms above, for partitions where few of many rules fire.
  std::span<const double> select(std::span<const double> firing,
                                 std::span<const std::size_t> active, rng& r);
  std::span<const double> greedy(std::span<const double> firing,
                                 std::span<const std::size_t> active, rng& r);

  /// The TD update for the last `select`, with x' given by its firing strengths.
  void update(double reward, std::span<const double> next_firing);
  /// As update, with the rules of x' that fire (as for select).
  void update(double reward, std::span<const double> next_firing,
              std::span<const std::size_t> next_active);
  /// The TD update for the last `select` when x' is terminal (V(x') = 0); clears the traces.
  void update_terminal(double reward) noexcept;
  void end_episode() noexcept;

  /// Q(x, U) of the last `select`.
  double q_value() const noexcept { return m_q_value; }
  /// delta of the last update.
  double td_error() const noexcept { return m_delta; }
  /// V(x) = sum_i phi_i max_j q[i][j] for the firing strengths given.
  double value(std::span<const double> firing);
  /// As value, with the rules that fire (as for select).
  double value(std::span<const double> firing, std::span<const std::size_t> active);
  /// The normalised firing strengths and chosen candidates of the last `select`.
  std::span<const double> firing() const noexcept { return m_phi; }
  std::span<const std::size_t> chosen() const noexcept { return m_chosen; }

  std::size_t rules() const noexcept { return m_table.rules(); }
  std::size_t actions() const noexcept { return m_table.actions(); }
  std::size_t outputs() const noexcept { return m_table.outputs; }
  const fuzzy_q_table& table() const noexcept { return m_table; }
  fuzzy_q_table& table() noexcept { return m_table; }
  const eligibility_traces& traces() const noexcept { return m_e; }
  const learner_params& params() const noexcept { return m_params; }
  rl::policy& policy() noexcept { return m_params.policy; }

  /// {"params": learner_params, "table": fuzzy_q_table}.
  nlohmann::json save() const;
  /// Replaces params and table; shapes must match. Throws gnp::input_error naming the field;
  /// the learner is unchanged on error.
  void load(const nlohmann::json& j, const std::string& path = "");

 private:
  /// Lists the positive entries of `firing` into m_scan (checking every entry).
  void scan(std::span<const double> firing);
  /// out = firing / sum over `active`; the entries of `out_active` (the last rules written to
  /// `out`) are cleared first, and out_active becomes `active`.
  void normalise(std::span<const double> firing, std::span<const std::size_t> active,
                 std::vector<double>& out, std::vector<std::size_t>& out_active) const;
  void infer(rng& r, bool explore);
  void learn(double delta) noexcept;

  fuzzy_q_table m_table;
  learner_params m_params;
  eligibility_traces m_e;
  std::vector<double> m_phi;
  std::vector<double> m_next_phi;
  std::vector<std::size_t> m_active;       ///< the rules with m_phi > 0, ascending
  std::vector<std::size_t> m_next_active;  ///< those of m_next_phi
  std::vector<std::size_t> m_scan;         ///< scratch of the dense forms
  std::vector<std::size_t> m_chosen;
  std::vector<double> m_action;
  double m_q_value = 0;
  double m_delta = 0;
  bool m_pending = false;
};

}  // namespace gnp::rl

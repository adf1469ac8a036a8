#pragma once
// The GNP genome space: the node library, the node counts, the execution time costs and the
// GNP-RL settings, built from a config's `genome.params` (schema: `param_schema()`).
//
// Parameters:
//   library             array of node-library entries; each is a node function id
//                       ("ball-angle") or {"id", "params", "name", "count"}: `name` (default:
//                       the id) is what genomes store, `count` (default nodes_per_function) how
//                       many nodes of a fresh genome have it as their first sub-node's function
//   nodes_per_function  default count of an entry (3)
//   sub_nodes           sub-nodes per node: 1 is plain GNP, more is GNP-RL (the extra ones get
//                       random functions of the node's type)
//   judgment_time, processing_time   time delay of each node type, time units (1, 5)
//   step_budget         time units one control step may spend (5)
//   max_nodes_per_step  guard against endless loops of zero-cost judgments (64)
//   learning            GNP-RL: online Sarsa on/off (false)
//   learner             GNP-RL: rl::learner_params JSON (rl/learner_params.hpp), as the
//                       learning controllers take it: alpha, gamma, lambda (0: one-step Sarsa,
//                       else Sarsa(lambda)), traces, trace_cutoff, initial_q (the Q-value of a
//                       new or mutated sub-node) and the sub-node choice's policy (default
//                       epsilon-greedy, epsilon 0.1)
//   fuzzy_judgments, fuzzy_width
//                       draw judgment branches by membership near thresholds, and the width of
//                       the membership ramps as a fraction of the gap between thresholds
// A fresh genome has one start node (node 0) followed by the library's nodes in library order,
// so node i has the same type in every genome of a space and node-wise crossover keeps types.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/rng.hpp"
#include "core/schema.hpp"
#include "evo/gnp_genome.hpp"
#include "evo/node_function.hpp"
#include "rl/learner_params.hpp"

namespace gnp::evo {

struct library_entry {
  std::string name;       ///< unique within the library; what sub-nodes store
  std::string id;         ///< the registered node function
  nlohmann::json params;  ///< its resolved parameters
  std::size_t count = 0;  ///< nodes of a fresh genome with this as first function
  node_type type = node_type::processing;
  int branches = 1;
  bool uses_param = false;
  std::shared_ptr<const node_function> prototype;
};

/// GNP-RL settings (see gnp_program.hpp for the update): whether the Q-values learn, and the
/// learner's parameters (gamma discounts per node transition).
struct rl_options {
  bool learning = false;
  rl::learner_params learner;

  /// Sub-nodes chosen epsilon-greedily with a constant `epsilon` from now on.
  void set_epsilon(double epsilon) { learner.policy = rl::policy::epsilon_greedy(epsilon); }
  /// The same options learning nothing and choosing greedily (tests and replays).
  rl_options frozen() const {
    rl_options o = *this;
    o.learning = false;
    o.set_epsilon(0.0);
    return o;
  }
};

/// Execution settings (see gnp_program.hpp).
struct execution_options {
  std::uint32_t judgment_time = 1;
  std::uint32_t processing_time = 5;
  std::uint32_t step_budget = 5;
  std::uint32_t max_nodes_per_step = 64;
  bool fuzzy_judgments = false;
  double fuzzy_width = 0.5;
};

class gnp_space {
 public:
  /// From resolved `genome.params`; throws input_error naming the field (`library[2].id`).
  explicit gnp_space(const nlohmann::json& params);

  static const schema& param_schema();
  /// `params` with the flat GNP-RL keys of earlier versions (epsilon, alpha, gamma, lambda,
  /// replacing_traces, q_init), which the resolved configs of their runs and checkpoints hold,
  /// turned into the `learner` object they mean; throws input_error when both forms are given.
  static nlohmann::json upgrade_params(const nlohmann::json& params);
  /// The default node library (every soccer node but the controller node).
  static nlohmann::json default_library();

  gnp_genome random(rng& r) const;

  /// Binds the library's functions to the trained models they run (core/model_source.hpp):
  /// called once before a run, and by whoever rebuilds a run's space to test or show it.
  void bind_models(model_source& models);

  /// Structure plus library: every function name known, of the node's type, with the right
  /// branch count. Throws input_error naming the field.
  void validate(const gnp_genome& g) const;

  const std::vector<library_entry>& library() const noexcept { return m_library; }
  /// The entry called `name`, or nullptr.
  const library_entry* find(const std::string& name) const noexcept;
  /// Library indices of the entries of type `t`.
  const std::vector<std::uint32_t>& functions_of(node_type t) const noexcept {
    return t == node_type::judgment ? m_judgments : m_processings;
  }

  std::size_t node_count() const noexcept { return m_node_count; }
  std::size_t sub_nodes() const noexcept { return m_sub_nodes; }
  const rl_options& rl() const noexcept { return m_rl; }
  const execution_options& execution() const noexcept { return m_exec; }
  std::uint32_t time_delay(node_type t) const noexcept {
    return t == node_type::judgment     ? m_exec.judgment_time
           : t == node_type::processing ? m_exec.processing_time
                                        : 0;
  }

  /// A connection target for node `from`: uniform over [1, size) without `from`.
  std::uint32_t random_connection(std::uint32_t from, rng& r) const noexcept;
  /// A fresh sub-node of library entry `entry` for node `from` (random param and connections,
  /// Q = learner.initial_q).
  sub_node random_sub(std::uint32_t entry, std::uint32_t from, rng& r) const;

 private:
  std::vector<library_entry> m_library;
  std::vector<std::uint32_t> m_judgments, m_processings;
  std::size_t m_node_count = 0;
  std::size_t m_sub_nodes = 1;
  rl_options m_rl;
  execution_options m_exec;
};

static_assert(Genome<gnp_genome>);

}  // namespace gnp::evo

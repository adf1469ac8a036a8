#pragma once
// The GNP executor: runs a genome as a robot controller (a sim::controller, so the episode
// runner drives it), with GNP-RL online learning.
//
// Execution. Each control step has a time budget (`step_budget`, 5 by default). Starting at the
// current node, the executor runs nodes and adds up their time delays (judgment 1, processing 5
// by default) until the budget is spent: a judgment node measures and follows the branch's
// connection; a processing node changes the step's command and follows its connection. The
// next step resumes where this one stopped, so a program is a state machine over time. When no
// processing node ran in a step the last command is repeated (the robot keeps doing what it was
// doing). A step executes at most `max_nodes_per_step` nodes (a guard against endless loops of
// zero-cost judgments; `guard_trips()` counts how often it ended a step). `reset` starts every
// episode at the start node's successor with the command `stop`.
//
// GNP-RL. Every visit to a node with several sub-nodes picks one by the learner's policy
// (rl/policy.hpp: epsilon-greedy by default, ties broken by a seeded draw, never by index
// order); a program whose policy is greedy (epsilon-greedy with a constant 0, as in the tests)
// picks rl::greedy_action and draws only on ties. With learning on, Sarsa runs over the
// sequence of executed sub-nodes through rl::td_update (rl/td_control.hpp): when sub-node a' of
// the next node is picked after a of the previous one,
//     delta = r + gamma Q(a') - Q(a),   Q(a) += alpha delta,
// where r is the sum of the rewards the episode runner gave (`learn`) since a was picked (zero
// between the judgments of one step). With lambda > 0 this is Sarsa(lambda) with the learner's
// accumulating or replacing traces and trace cut-off (rl/eligibility_traces.hpp). The time limit
// of an episode is not a terminal state: the reward after the last pick is not used. Q-values
// persist across the episodes the executor runs; `write_back` copies them into a genome, so they
// are stored, inherited and learned further by the offspring.
//
// Fuzzy judgments (option). Near each threshold t of a judgment, inside [t - h, t + h] with
// h = fuzzy_width / 2 times the smaller gap to a neighbouring threshold, the memberships of the
// two adjacent branches ramp linearly (they sum to 1); the branch is drawn with probability
// proportional to its membership. Elsewhere the branch is crisp.
//
// Randomness (epsilon-greedy choices, fuzzy draws) comes from
// rng::stream(ctx.seed, {ctx.episode_index, stream_key, tag("gnp")}) in `reset`, where
// `stream_key` is set by whoever evaluates the program (0 by default).
//
// `act` allocates nothing; a program is built once per evaluation (allocation happens there).

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "evo/gnp_space.hpp"
#include "rl/td_control.hpp"
#include "sim/controller.hpp"

namespace gnp::evo {

class gnp_program final : public sim::controller {
 public:
  /// Compiles `g` against the space's library; throws input_error (from gnp_space::validate)
  /// if the genome does not fit it. Uses the space's GNP-RL settings, or `rl` when given.
  gnp_program(const gnp_space& space, const gnp_genome& g);
  gnp_program(const gnp_space& space, const gnp_genome& g, const rl_options& rl);
  gnp_program(const gnp_program& other);
  gnp_program& operator=(const gnp_program&) = delete;

  void set_stream_key(std::uint64_t key) noexcept { m_stream_key = key; }

  void reset(const sim::episode_context& ctx) override;
  sim::command act(const sim::observation& obs) override;
  /// GNP-RL learning, or a node function that learns on line (evo/node_function.hpp).
  bool learns() const override { return m_rl.learning || !m_learning_functions.empty(); }
  void learn(const sim::observation& next, double reward) override;
  void end_episode(const sim::observation& last) override;
  sim::controller_ptr clone() const override { return std::make_unique<gnp_program>(*this); }
  /// {"q": [Q-values in node and sub-node order]}.
  nlohmann::json to_json() const override;
  void from_json(const nlohmann::json& state) override;

  /// Copies the Q-values into `g` (a genome of the same shape as the compiled one).
  void write_back(gnp_genome& g) const;

  /// Visits per node (node 0 counts episodes) and per sub-node (node-major order), since
  /// construction or `clear_counters`.
  const std::vector<std::uint64_t>& node_visits() const noexcept { return m_node_visits; }
  const std::vector<std::uint64_t>& sub_visits() const noexcept { return m_sub_visits; }
  std::uint64_t guard_trips() const noexcept { return m_guard_trips; }
  void clear_counters() noexcept;

  /// The node the next step starts at.
  std::uint32_t current_node() const noexcept { return m_current; }

  /// Sees every node the program executes, for traces and replays.
  class node_observer {
   public:
    virtual ~node_observer() = default;
    /// Node `node` ran with its sub-node `sub` (0 for a node of one sub-node) during the step,
    /// before the step's command is returned; nodes arrive in execution order.
    virtual void on_node(std::uint32_t node, std::uint32_t sub) = 0;
  };
  /// The same step as `act`, telling `observer` every node it executes. A separate entry point,
  /// so `act`, which evaluation runs, is the same code as without observers.
  sim::command act_observed(const sim::observation& obs, node_observer& observer);

  const std::vector<double>& q_values() const noexcept { return m_q; }
  const rl_options& rl() const noexcept { return m_rl; }

 private:
  static constexpr std::uint32_t npos = std::numeric_limits<std::uint32_t>::max();

  struct c_node {
    std::uint32_t first_sub;
    std::uint32_t sub_count;
    std::uint32_t time;
    node_type type;
  };
  struct c_sub {
    std::uint32_t function;          ///< index into m_functions
    std::uint32_t first_connection;  ///< into m_connections
    std::uint32_t first_threshold;   ///< into m_thresholds / m_half_widths
    std::uint32_t thresholds;
    double param;
  };

  template <bool observed>
  sim::command run_step(const sim::observation& obs, node_observer* observer);
  std::uint32_t choose(const c_node& n) noexcept;
  std::uint32_t branch(const c_sub& s, const sim::observation& obs) noexcept;
  void sarsa(std::uint32_t next_sub) noexcept;

  execution_options m_exec;
  rl_options m_rl;
  std::vector<std::unique_ptr<node_function>> m_functions;  ///< one per library entry
  std::vector<std::uint32_t> m_learning_functions;          ///< those that learn this episode
  std::vector<c_node> m_nodes;
  std::vector<c_sub> m_subs;
  std::vector<std::uint32_t> m_connections;
  std::vector<double> m_thresholds;
  std::vector<double> m_half_widths;
  std::vector<double> m_q;
  rl::td_update m_td;
  bool m_greedy = false;  ///< the policy is greedy: no draw but on ties
  std::vector<std::uint64_t> m_node_visits;
  std::vector<std::uint64_t> m_sub_visits;
  std::uint64_t m_guard_trips = 0;

  // Episode state.
  rng m_rng;
  std::uint64_t m_stream_key = 0;
  std::uint32_t m_current = 1;
  std::uint32_t m_prev_sub = npos;
  double m_pending_reward = 0.0;
  sim::command m_command;
};

}  // namespace gnp::evo

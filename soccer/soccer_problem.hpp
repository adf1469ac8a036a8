#pragma once
// The soccer evaluation problem of the `gnp` genome kind (`problem_registry<gnp_genome>()` id
// "soccer"): an individual's program drives the simulated robot for `episodes` episodes of
// `episode.steps` control steps, and a fitness function scores them.
//
// Parameters:
//   world      the field and robot (sim world_def; null: FIRA defaults)
//   episode    sim episode options (steps, on_reach, reach_point, ...; default 600 steps = 10 s)
//   episodes   episodes per evaluation (E, default 3)
//   scenario   the scenario starts are drawn from (default "random")
//   fitness    the fitness function (default "ball-pursuit")
//   reward     the per-step reward for GNP-RL (default "pursuit-progress", control/reward.hpp;
//   null: none) learning   null: the genome space's setting; true/false overrides it (testing mode:
//   false) epsilon    null: the space's; a number overrides it
//
// Common random numbers: episode e of generation g runs with the episode seed
// `ctx.shared_stream(tag("soccer.episodes")).next()` and index e, so every individual of a
// generation sees the same starts and respawns (and the elites, re-evaluated every generation,
// meet new ones: `reevaluate_each_generation()` is true). The program's own random choices
// (epsilon-greedy, fuzzy judgments) come from the individual's stream `ctx.stream()`.
// With learning on, the Q-values learned online are written back into the genome.
//
// Tests outside evolution do not use this context: they go through the test battery
// (test_battery.hpp), whose starts depend on a test seed only.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/reward.hpp"
#include "core/problem.hpp"
#include "evo/gnp_program.hpp"
#include "evo/gnp_space.hpp"
#include "fitness/fitness_function.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "soccer/scored_episodes.hpp"

namespace gnp::soccer {

/// Overrides for a run outside evolution (testing on another scenario, fewer episodes).
struct soccer_run_options {
  const sim::scenario* scenario = nullptr;  ///< null: the problem's
  std::optional<std::size_t> episodes;      ///< null: the problem's
  std::optional<bool> learning;             ///< null: the problem's
  std::optional<double> epsilon;            ///< null: the problem's
};

class soccer_problem final : public problem<evo::gnp_genome> {
 public:
  /// From resolved parameters; throws input_error naming the field.
  soccer_problem(const nlohmann::json& params, const evo::gnp_space& space);

  evaluation evaluate(evo::gnp_genome& genome, const eval_context& ctx) const override;
  std::vector<std::string> objective_names() const override { return m_objective_names; }
  bool reevaluate_each_generation() const override { return true; }

  /// One evaluation with everything it measured; writes learned Q-values back into `genome`
  /// when learning is on.
  soccer_run run(evo::gnp_genome& genome, const eval_context& ctx,
                 const soccer_run_options& options = {}) const;

  /// The problem's episodes, scoring and reward on `scenario` (null: the problem's), for any
  /// controller: `run_scored_episodes` with this problem's world, episode options, fitness
  /// function and reward.
  soccer_run run_episodes(sim::controller& controller, std::uint64_t episode_seed,
                          std::size_t count, const sim::scenario* scenario = nullptr) const;

  const sim::world_def& world() const noexcept { return m_world; }
  const sim::episode_options& episode() const noexcept { return m_episode; }
  std::size_t episodes() const noexcept { return m_episodes; }
  const evo::gnp_space& space() const noexcept { return m_space; }
  /// The GNP-RL settings evaluations use (the space's with this problem's overrides).
  const evo::rl_options& rl() const noexcept { return m_rl; }

  static const schema& param_schema();

 private:
  const evo::gnp_space& m_space;
  sim::world_def m_world;
  sim::episode_options m_episode;
  std::size_t m_episodes;
  sim::scenario_ptr m_scenario;
  fitness::fitness_function_ptr m_fitness;
  control::reward_ptr m_reward;
  evo::rl_options m_rl;
  std::vector<std::string> m_objective_names;
};

}  // namespace gnp::soccer

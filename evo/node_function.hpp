#pragma once
// Node functions: what a GNP judgment or processing node does, registered by string id with a
// parameter schema (`node_function_registry()`), so a config's node library names them as data.
//
// A judgment function measures one number of the observation (`measure`) and splits it by fixed
// ascending `thresholds` into `branches() = thresholds().size() + 1` branches: branch b holds
// the values x with t[b-1] <= x < t[b]. The executor picks the branch (crisply, or with fuzzy
// judgments by drawing among the two branches whose membership ramps overlap near a threshold,
// see gnp_program.hpp), so a judgment function only measures.
//
// A processing function changes the command of the step (`process`). It gets the observation,
// its sub-node's `param` gene in [0, 1] (`uses_param()` says whether the function reads it) and
// the command as the last processing node left it, so actions can compose (a turn keeps the
// forward speed).
//
// Stateful functions (a whole controller run as a node) get `reset` before every episode and
// `end_episode` after it; `clone` must return an independent deep copy (one per executor). A
// function that learns on line (a trained controller in learning mode) gets `learn` after each
// step it drove.
//
// Adding a node function: derive from `node_function`, and register it from its source file:
//
//   [[maybe_unused]] const bool registered = [] {
//     node_function_registry().add({"my-sensor", "what it measures", schema,
//         [](const nlohmann::json& p) -> node_function_ptr { return ...; }});
//     return true;
//   }();
//
// then name it in a config's `genome.params.library`.

#include <memory>
#include <span>

#include <nlohmann/json.hpp>

#include "core/registry.hpp"
#include "evo/gnp_genome.hpp"
#include "sim/command.hpp"
#include "sim/controller.hpp"
#include "sim/observation.hpp"

namespace gnp::evo {

class node_function {
 public:
  virtual ~node_function() = default;

  /// judgment or processing (never start).
  virtual node_type type() const noexcept = 0;

  /// Judgment: the measured quantity, in the unit its thresholds use.
  virtual double measure(const sim::observation& obs) const noexcept {
    (void)obs;
    return 0.0;
  }
  /// Judgment: ascending thresholds; empty for a processing function.
  virtual std::span<const double> thresholds() const noexcept { return {}; }
  /// Judgment: thresholds().size() + 1; processing: 1.
  int branches() const noexcept { return static_cast<int>(thresholds().size()) + 1; }

  /// Processing: sets or changes `cmd` for the step.
  virtual void process(const sim::observation& obs, double param, sim::command& cmd) {
    (void)obs;
    (void)param;
    (void)cmd;
  }
  /// Whether `process` reads its sub-node's param gene (parameter mutation skips the others).
  virtual bool uses_param() const noexcept { return false; }

  virtual void reset(const sim::episode_context& ctx) { (void)ctx; }
  virtual void end_episode(const sim::observation& last) { (void)last; }

  /// True when the function learns on line (asked after `reset`): the program then calls
  /// `learn` after every step in which this function's `process` ran.
  virtual bool learns() const { return false; }
  /// `next`: the observation after the step; `reward`: the episode's reward for it (0 when the
  /// problem gives none). A function may score the step with a reward of its own instead.
  virtual void learn(const sim::observation& next, double reward) {
    (void)next;
    (void)reward;
  }

  virtual std::unique_ptr<node_function> clone() const = 0;

  /// A function that runs a trained model gets it here (sim::controller::bind_models).
  virtual void bind_models(model_source& models) { (void)models; }
};

using node_function_ptr = std::unique_ptr<node_function>;

inline gnp::registry<node_function_ptr>& node_function_registry() {
  static gnp::registry<node_function_ptr> r("node function");
  return r;
}

}  // namespace gnp::evo

#pragma once
// Fitness functions: plug-ins that score one episode of a controller as it runs.
//
// The soccer problem (soccer_problem.hpp) drives each episode through the sim episode runner and
// hands every step to the fitness function, so nothing needs a stored trace:
//
//   begin()                                  before the episode's first step
//   observe(before, cmd, after)              after each step: the observation the command was
//                                            chosen at, the command, and the observation it led
//                                            to (`after.events`: reaches, contacts, episode end)
//   finish() -> {score, objectives}          after the last step
//
// `score` is higher-is-better; an individual's fitness is the mean score over its episodes and
// each objective the mean over the episodes where it is defined (NaN entries are skipped).
// `objective_names()` names the objectives in order. One instance scores one episode at a time;
// the problem gives each evaluation its own `clone()`, so instances need not be thread-safe.
//
// Adding one: derive, then register from the source file with a schema of its parameters:
//
//   [[maybe_unused]] const bool registered = [] {
//     fitness_function_registry().add({"my-fitness", "what it rewards", schema,
//         [](const nlohmann::json& p) -> fitness_function_ptr { return ...; }});
//     return true;
//   }();
//
// and name it in a config: "problem": {"id": "soccer", "params": {"fitness": "my_fitness"}}.

#include <memory>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "sim/command.hpp"
#include "sim/observation.hpp"

namespace gnp::fitness {

struct episode_score {
  double score = 0.0;              ///< higher is better
  std::vector<double> objectives;  ///< in the order of objective_names(); NaN: undefined
};

class fitness_function {
 public:
  virtual ~fitness_function() = default;
  virtual std::vector<std::string> objective_names() const = 0;
  virtual void begin() = 0;
  virtual void observe(const sim::observation& before, const sim::command& cmd,
                       const sim::observation& after) noexcept = 0;
  virtual episode_score finish() = 0;
  virtual std::unique_ptr<fitness_function> clone() const = 0;
};

using fitness_function_ptr = std::unique_ptr<fitness_function>;

inline gnp::registry<fitness_function_ptr>& fitness_function_registry() {
  static gnp::registry<fitness_function_ptr> r("fitness function");
  return r;
}

}  // namespace gnp::fitness

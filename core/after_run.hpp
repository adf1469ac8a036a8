#pragma once
// Steps that run once an experiment has finished: tests of the best individual, summaries.
// A config lists them under `after_run` as plug-in references, in order:
//
//   "after_run": [{"id": "soccer-test", "params": {"scenarios": ["test-set"]}}]
//
// They run when the run ends by a stop criterion (not when a signal stops it), after `gnp run`
// and after a `gnp resume` that finishes the run, on single-population runs. They read what the
// run wrote (RUN/config.json, checkpoints, best.json) and may write files into RUN; they are
// not part of the experiment's identity, so a finished run's tests can change without making
// its checkpoints foreign. Registered by id from the folder that knows the experiment:
//
//   after_run_registry().add({"my-report", "doc", schema, [](const json& p) { ... }});

#include <filesystem>
#include <iosfwd>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/registry.hpp"

namespace gnp {

struct after_run_context {
  std::filesystem::path dir;     ///< the run directory
  const nlohmann::json& config;  ///< the run's resolved config
  int threads = 0;               ///< 0: all cores
  bool quiet = false;
  std::ostream& out;  ///< where tables go (standard output)
};

class after_run_step {
 public:
  virtual ~after_run_step() = default;
  virtual void run(const after_run_context& ctx) const = 0;
};

using after_run_ptr = std::unique_ptr<after_run_step>;

inline registry<after_run_ptr>& after_run_registry() {
  static registry<after_run_ptr> r("after-run step");
  return r;
}

/// Runs the `after_run` steps of a resolved config, in order.
void run_after_run_steps(const after_run_context& ctx);

}  // namespace gnp

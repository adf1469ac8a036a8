#pragma once
// Run directories: making one, continuing one, and reading what a run made.
//
// A run directory holds config.json (the resolved config), checkpoints/gen-NNNNNN.json,
// stats.csv, best.json and models/ (the trained node models its config names, by the hash of
// their training config; control/model_store.hpp). `gnp run`, `gnp resume` and
// `gnp compare` make and continue runs with `run_or_resume`; `gnp eval RUN`, `gnp show`, the
// `gnp-run` controller and the after-run test read them with `load_run_experiment` and
// `load_newest_population`. All of them find the checkpoint to use with
// `use_newest_checkpoint`: the newest one that reads, older ones when it does not.
//
// Nothing here deletes a run: a checkpoint that cannot be read is, when resuming, renamed to
// FILE.corrupt (kept for inspection, out of the way of the names checkpoints use).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/model_store.hpp"
#include "core/experiment.hpp"
#include "core/individual.hpp"
#include "core/population.hpp"
#include "evo/gnp_space.hpp"
#include "soccer/soccer_problem.hpp"

namespace gnp::soccer {

/// Creates a new run directory with its checkpoints/ folder; refuses (input_error naming
/// `--out`) one that already holds a run.
void prepare_run_directory(const std::filesystem::path& dir);

/// Tries the checkpoints of `run_dir`/checkpoints newest first and calls `use(document, file)`
/// with the first whose document reads (format, version and `config_hash` checked). A file that
/// does not read, or for which `use` throws corrupt_checkpoint, is skipped: with `set_aside`
/// renamed to FILE.corrupt and reported on `warnings` (when not null). Returns false when no
/// checkpoint was used. An input_error (another version or config) propagates.
bool use_newest_checkpoint(
    const std::filesystem::path& run_dir, const std::string& config_hash, bool set_aside,
    std::ostream* warnings,
    const std::function<void(const nlohmann::json&, const std::filesystem::path&)>& use);

enum class run_start {
  fresh,           ///< a new run; the directory must not hold one
  resume,          ///< continue from the newest valid checkpoint; input_error when there is none
  resume_or_fresh  ///< continue when a valid checkpoint exists, else start again in place
};

struct run_or_resume_options {
  run_start start = run_start::fresh;
  /// resume: write `resolved` over config.json once a checkpoint to resume from is found (a new
  /// stop criterion).
  bool rewrite_config = false;
  std::ostream* log = nullptr;       ///< "run directory ...", "resuming ... from ..."; null: quiet
  std::ostream* warnings = nullptr;  ///< skipped checkpoints; null: silent
};

/// Runs or resumes the experiment `resolved` in `request.settings.dir` and returns the engine's
/// exit status (0, or 128 + signal). A fresh start writes config.json. The run's node models are
/// those of DIR/models, trained there when missing, or taken from `request.models` (a store
/// shared by several runs) when given, and copied there. Throws input_error naming
/// the directory (no valid checkpoint to resume from) or `--out` (a fresh start over a run).
int run_or_resume(const nlohmann::json& resolved, const run_request& request,
                  const run_or_resume_options& options);

/// A run's genome space and soccer problem, rebuilt from its resolved config, its trained nodes
/// bound.
struct soccer_experiment {
  nlohmann::json config;  ///< resolved
  /// The run's own models (load_run_experiment); null when the caller's store was used.
  std::unique_ptr<control::model_store> models;
  std::unique_ptr<evo::gnp_space> space;
  std::unique_ptr<problem<evo::gnp_genome>> owner;
  const soccer_problem* soccer = nullptr;
};

/// From a config (resolved or not), its trained nodes bound to `models`; `where` (a file) prefixes
/// errors. Throws input_error when the config is not a `gnp` experiment on the `soccer` problem.
soccer_experiment load_soccer_experiment(const nlohmann::json& config, const std::string& where,
                                         model_source& models);
/// From RUN/config.json, with the models of RUN/models (trained there when missing, reported on
/// `log` when not null).
soccer_experiment load_run_experiment(const std::filesystem::path& run_dir,
                                      std::ostream* log = nullptr);

/// The population of a run's newest valid checkpoint (older ones are tried when it is
/// unreadable; nothing is renamed).
struct run_population {
  std::filesystem::path checkpoint;
  std::uint64_t generation = 0;
  population<evo::gnp_genome> pop;
  std::vector<std::size_t> order;  ///< slots, fittest first
};
/// Throws input_error naming RUN/checkpoints when no checkpoint reads.
run_population load_newest_population(const soccer_experiment& x,
                                      const std::filesystem::path& run_dir);

}  // namespace gnp::soccer

#pragma once
// Experiments: a resolved config turned into something that runs, whatever its genome type.
//
// A config names its genome kind (`genome.id`); each genome kind registers an
// `experiment_kind` that resolves configs of that kind (every default filled, every plug-in
// checked) and builds the engine for it. The command line sees only this type-erased interface.
//
// Config layout (all kinds):
//   description      free text
//   seed             the run seed; every random stream derives from it
//   population_size  individuals per generation
//   genome           {id, params}: the genome kind and its space (bounds, sizes, node library)
//   problem          {id, params}: what is evaluated (a registered problem of that kind)
//   pipeline         [{id, params}, ...]: the stages of one generation
//   stop             {generations, max_evaluations, target_fitness, max_seconds}
//   checkpoint       {keep_last, keep_every, format}
//   islands          optional: the island model (core/islands/island_config.hpp); a pipeline
//                    of a config with islands gets a `migrate` stage before `checkpoint`
//   after_run        [{id, params}, ...]: steps run once the run has finished (after_run.hpp)
// The SHA-256 of everything but `stop`, `after_run` (and `islands.timeout_seconds`) identifies the
// experiment: a run may be resumed with more generations or another budget, never with another
// experiment.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/model_source.hpp"
#include "core/stage.hpp"

namespace gnp {

struct run_request {
  run_settings settings;
  int threads = 0;  ///< 0: all hardware threads
  /// Where the run's trained node models come from (core/model_source.hpp); bound before the
  /// first generation. Null for an experiment that names no trained model; one that does and
  /// gets none fails when its first node runs.
  model_source* models = nullptr;
};

struct island_hooks;   // core/islands/island_hooks.hpp
struct island_result;  // core/islands/island_hooks.hpp

class experiment {
 public:
  virtual ~experiment() = default;
  /// Starts a new run in `settings.dir` (config.json is already there). Returns the exit
  /// status: 0 when a stop criterion ended it, 128 + signal when a signal did.
  virtual int run(const run_request& request) = 0;
  /// Continues from a checkpoint document (already checked against the config's hash).
  virtual int resume(const nlohmann::json& checkpoint, const run_request& request) = 0;
  /// One island of an island-model run (core/islands/island_runner.hpp drives these): like
  /// `run` and `resume`, with the island's seed, ids, link and collective stop decisions;
  /// prints nothing at the end.
  virtual island_result run_island(const run_request& request, const island_hooks& hooks) = 0;
  virtual island_result resume_island(const nlohmann::json& checkpoint, const run_request& request,
                                      const island_hooks& hooks) = 0;
};

class experiment_kind {
 public:
  virtual ~experiment_kind() = default;
  /// The complete config; throws input_error with the field path.
  virtual nlohmann::json resolve(const nlohmann::json& config) const = 0;
  virtual std::unique_ptr<experiment> create(const nlohmann::json& resolved) const = 0;
  /// The pipeline used when a config gives none.
  virtual nlohmann::json default_pipeline() const = 0;
  /// Documentation of the kind-specific fields of a resolved config, by JSON pointer.
  virtual std::map<std::string, std::string> field_docs(const nlohmann::json& resolved) const = 0;
};

/// Genome kinds by id.
std::map<std::string, const experiment_kind*>& experiment_kinds();
void add_experiment_kind(const std::string& genome_id, const experiment_kind* kind);

/// A step applied to a raw config of one genome kind before it is resolved, given the run seed
/// (the config's `seed`, or its default); it returns the config to resolve. Soccer experiments
/// use one to derive the training seeds of their trained node models from the run seed
/// (soccer/trained_nodes.hpp). A config whose seed is not a valid seed is left to `resolve`.
using config_preparer = nlohmann::json (*)(nlohmann::json config, std::uint64_t seed);
void add_config_preparer(const std::string& genome_id, config_preparer prepare);

/// Resolves any config: dispatches on `genome.id` (after the kind's config preparers).
nlohmann::json resolve_config(const nlohmann::json& config);
std::unique_ptr<experiment> make_experiment(const nlohmann::json& resolved);

/// SHA-256 of the config's identity: the resolved config less `stop` and `after_run`.
std::string config_identity_hash(const nlohmann::json& resolved);

/// Resolves the kind-independent fields (seed, population_size, stop, checkpoint, description)
/// and copies genome/problem/pipeline through for the kind to resolve.
nlohmann::json resolve_common_fields(const nlohmann::json& config);

/// The resolved config printed with a `//` line of documentation before every field.
std::string annotate_config(const nlohmann::json& resolved);

}  // namespace gnp

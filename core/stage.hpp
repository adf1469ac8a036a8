#pragma once
// Stages: a generation is a pipeline of named stages, configured in JSON, for example
//   evaluate -> hill_climb -> log -> checkpoint -> select -> vary.
// A stage is a plug-in registered per genome type by string id (`stage_registry<G>()`) and
// works on the engine state. The pipeline must hold exactly one `checkpoint` stage: a resumed
// run continues with the stage after it, so everything a later stage needs from earlier ones
// must be in the checkpoint (the evaluated population, the best so far, the length of stats.csv).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/file_appender.hpp"
#include "core/individual.hpp"
#include "core/parallel.hpp"
#include "core/population.hpp"
#include "core/problem.hpp"
#include "core/registry.hpp"
#include "core/statistics.hpp"

namespace gnp {

class island_link;  // core/islands/island_link.hpp

/// Settings of one invocation of the engine that are not part of the experiment's identity.
struct run_settings {
  std::filesystem::path dir;  ///< the run directory
  bool quiet = false;         ///< no progress line
  std::string command = "gnp";
};

template <Genome G>
struct engine_state {
  // Fixed for the whole run.
  std::uint64_t seed = 0;
  const typename G::space_type* space = nullptr;
  const problem<G>* prob = nullptr;
  std::string problem_id;
  std::size_t population_size = 0;
  nlohmann::json config;    ///< the resolved config
  std::string config_hash;  ///< SHA-256 of the config's identity (everything but `stop`)
  const run_settings* settings = nullptr;
  parallel_executor* executor = nullptr;
  std::chrono::steady_clock::time_point started{};
  /// The island model's connection to the other islands; null in a plain run.
  island_link* islands = nullptr;

  // The evolving state; all of it is in the checkpoint.
  std::uint64_t generation = 0;
  std::uint64_t evaluations = 0;
  std::uint64_t next_id = 0;
  population<G> pop;
  std::optional<individual<G>> best;
  /// The statistics of the newest logged generation; the whole history is RUN/stats.csv.
  std::optional<generation_stats> last_stats;
  /// Bytes of RUN/stats.csv (header and one row per logged generation): a checkpoint records it,
  /// so that its size does not grow with the run and a resume can cut the file back to it.
  std::uint64_t stats_csv_bytes = 0;
  nlohmann::json problem_state;
  /// Tallies stages keep over the whole run (`hill_climb.attempts`, ...): results like the
  /// population, so a resume carries them on.
  std::map<std::string, std::uint64_t> counters;

  // Scratch passed between the stages after the checkpoint (rebuilt on resume).
  std::vector<std::size_t> parents;
  /// Per slot, the units the evaluation of this generation used (`evaluation::used`); empty for
  /// individuals the evaluate stage did not evaluate. Not in the checkpoint: a stage that reads
  /// it must follow `evaluate` with no checkpoint between them (the experiment checks this).
  std::vector<std::vector<std::uint32_t>> used;

  // Timing of the current generation, seconds per stage id (each id once, in pipeline order);
  // never part of the results.
  std::vector<std::pair<std::string, double>> stage_seconds;
  /// RUN/stats.csv, open for appending while an engine runs; null otherwise (the log stage then
  /// opens the file for its row).
  file_appender* stats_out = nullptr;

  /// Remembers `ind` as the best so far if it is fitter (ties keep the earlier one).
  void offer_best(const individual<G>& ind) {
    if (!best || fitter(ind.fitness, best->fitness)) best = ind;
  }
};

template <Genome G>
class stage {
 public:
  virtual ~stage() = default;
  virtual void run(engine_state<G>& state) = 0;
  /// Completes work a stage left running in the background (the engine calls it before it
  /// returns); rethrows a failure of that work.
  virtual void finish() {}
};

/// What a stage factory may consult.
template <Genome G>
struct stage_setup {
  const typename G::space_type& space;
  std::size_t population_size;
  std::size_t index;  ///< the stage's position in the pipeline
};

template <Genome G>
using stage_registry_type = registry<std::unique_ptr<stage<G>>, const stage_setup<G>&>;

template <Genome G>
stage_registry_type<G>& stage_registry() {
  static stage_registry_type<G> r(std::string("stage (") + G::kind_name + ")");
  return r;
}

}  // namespace gnp

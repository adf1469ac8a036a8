#pragma once
// Collective stop decisions and manifests of one island.
//
// The engine of every island calls `coordinate` after its checkpoint stage (and once on resume).
// All islands exchange their votes (generation, evaluations, best fitness, elapsed time, a
// pending signal) and the migration record of the generation, and all take the same decision:
// evaluations are summed (stop.max_evaluations is a budget for the whole run), the best and the
// elapsed time are the maxima over islands, and a signal seen by any island stops them all
// after this generation.
//
// The checkpoint stage writes in the background and waits for the previous write when it runs
// again, so at the decision of generation g every island's checkpoint of the previous decision's
// generation is complete: island 0 then writes that generation's manifest, and all islands wait
// for it before going on. `finish` does the same for the last generation once the engines have
// returned (their writes done), and merges the islands' stats.csv and best.json.

#include <filesystem>
#include <optional>
#include <string>

#include "core/engine.hpp"
#include "core/islands/island_link.hpp"

namespace gnp {

class island_coordinator {
 public:
  island_coordinator(island_link& link, std::filesystem::path run_dir, std::string config_hash,
                     std::string checkpoint_format);

  /// The stop_coordinator of this island's engine (collective).
  stop_vote coordinate(const stop_vote& mine);

  /// After this island's engine returned (collective): the last manifest, merged results.
  /// Returns the combined vote of the islands' final state.
  stop_vote finish(const stop_vote& mine);

 private:
  std::vector<stop_vote> exchange(const stop_vote& mine, nlohmann::json* records);
  void write_pending_manifest();

  island_link& m_link;
  std::filesystem::path m_run;
  std::string m_hash, m_format;
  std::optional<std::uint64_t> m_pending;  ///< generation of the previous decision
  nlohmann::json m_pending_records;        ///< its migration records, by island
};

/// The decision of all islands from their votes (in island order).
stop_vote combine_votes(const std::vector<stop_vote>& votes);

}  // namespace gnp

#pragma once
// The island model's settings: the optional top-level `islands` object of a config.
//
//   islands {
//     count               islands (populations of `population_size` each); with MPI, one per rank
//     migration_interval  migrate after every this many generations (after generation
//                         interval-1, 2*interval-1, ...)
//     migrants            individuals each island sends along each edge of the topology
//     topology            "ring" (island i receives from i-1), "fully_connected" (from every
//                         other island) or "random" (from one other island drawn anew at every
//                         migration from the run seed)
//     selection           who emigrates: a registered policy, "best" or "random"
//     replacement         whom immigrants replace: a registered policy, "worst" or "random"
//     timeout_seconds     how long an island waits for the others at a synchronisation point
//                         before it gives up with an error (a dead rank); not part of the
//                         experiment's identity
//   }
//
// Island i runs with its own seed, island_seed(run seed, i), and hands out individual ids from
// island_first_id(i), so an id names the island it was born on.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gnp {

enum class island_topology { ring, fully_connected, random };

struct island_config {
  std::size_t count = 4;
  std::size_t migration_interval = 10;
  std::size_t migrants = 2;
  island_topology topology = island_topology::ring;
  nlohmann::json selection;    ///< resolved {id, params}
  nlohmann::json replacement;  ///< resolved {id, params}
  double timeout_seconds = 600;

  /// Reads a resolved `islands` object.
  static island_config from_json(const nlohmann::json& resolved);

  /// True when a migration follows generation `generation`.
  bool migrates_after(std::uint64_t generation) const noexcept {
    return count > 1 && migrants > 0 && (generation + 1) % migration_interval == 0;
  }
};

/// The complete `islands` object for `given`; checks ranges and the relation of `migrants` to
/// `population_size` (the immigrants of one migration must leave room for the natives), and that
/// `checkpoint.keep_last` >= 3 (a manifest must outlive the next generation's checkpoints).
/// Throws input_error naming `islands.<field>`.
nlohmann::json resolve_islands(const nlohmann::json& given, std::size_t population_size,
                               long long keep_last);

/// Documentation of the fields, by JSON pointer below `/islands`.
std::vector<std::pair<std::string, std::string>> island_field_docs();

/// The seed of island `index`: derived from the run seed, never equal across islands.
std::uint64_t island_seed(std::uint64_t run_seed, std::size_t index) noexcept;

/// The first individual id of island `index` (index * 2^40): ids stay unique over islands.
constexpr std::uint64_t island_first_id(std::size_t index) noexcept {
  return static_cast<std::uint64_t>(index) << 40;
}
/// The island an id was handed out on.
constexpr std::size_t island_of_id(std::uint64_t id) noexcept {
  return static_cast<std::size_t>(id >> 40);
}

/// The islands that island `index` receives from after generation `generation`, in order.
std::vector<std::size_t> migration_sources(const island_config& c, std::size_t index,
                                           std::uint64_t run_seed, std::uint64_t generation);

}  // namespace gnp

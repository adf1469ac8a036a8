#pragma once
// What an island model hands the engine of one island, and what it gets back.

#include <cstdint>
#include <limits>

#include "core/engine.hpp"

namespace gnp {

class island_link;

struct island_hooks {
  island_link* link = nullptr;  ///< the other islands (required)
  std::uint64_t seed = 0;       ///< this island's seed (island_seed)
  std::uint64_t first_id = 0;   ///< first individual id of a new run (island_first_id)
  stop_coordinator coordinate;  ///< makes the stop decisions collective
};

struct island_result {
  stop_reason why;
  std::uint64_t generation = 0;                            ///< the last generation run
  std::uint64_t evaluations = 0;                           ///< this island's evaluations
  double best = std::numeric_limits<double>::quiet_NaN();  ///< this island's best fitness
};

}  // namespace gnp

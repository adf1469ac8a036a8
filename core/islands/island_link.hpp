#pragma once
// The connection of one island to the others: a transport-neutral collective exchange of bytes.
//
// Every island calls `all_gather` at the same points of the same generations (migration, stop
// decisions, manifests); each contributes a byte string and gets every island's string, by
// island index. The island model only ever moves serialised data (CBOR of nlohmann JSON)
// through it, so the in-process transport (threads) and the MPI transport (ranks) hand the
// islands the same bytes and the runs are identical.
//
// A transport fails instead of hanging: when another island does not arrive within the
// configured timeout, or has failed, `all_gather` throws `island_failure`.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gnp {

class island_failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class island_link {
 public:
  virtual ~island_link() = default;
  /// This island's index in [0, count()).
  virtual std::size_t index() const noexcept = 0;
  virtual std::size_t count() const noexcept = 0;
  /// Collective: returns the contributions of all islands, by index (this one's included).
  virtual std::vector<std::string> all_gather(const std::string& mine) = 0;

  /// The migration this island took part in during the current generation (set by the migrate
  /// stage, collected at the stop decision into the manifest); null when none.
  nlohmann::json migration_record;
};

}  // namespace gnp

#pragma once
// The Genome concept: what the engine needs of a genome type G.
//
// - copyable (offspring are copies that operators change);
// - JSON round trip through nlohmann's ADL `to_json` / `from_json` (checkpoints);
// - a stable 64-bit `genome_hash(g)` that depends only on the genome's content, the same on
//   every run and machine (statistics count unique genomes with it);
// - `G::space_type`: the genome space, built from the config's `genome.params`, that draws random
//   genomes and that operators and problems consult (bounds, node library, sizes).

#include <concepts>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/rng.hpp"

namespace gnp {

template <class G>
concept Genome = std::copyable<G> && requires(const G& g, nlohmann::json& j, rng& r) {
  { genome_hash(g) } -> std::same_as<std::uint64_t>;
  {nlohmann::json(g)};
  { j.get<G>() } -> std::same_as<G>;
  typename G::space_type;
  { std::declval<const typename G::space_type&>().random(r) } -> std::same_as<G>;
};

/// FNV-1a over raw bytes, for genome hashes.
inline std::uint64_t fnv1a(const void* data, std::size_t size,
                           std::uint64_t h = 0xcbf29ce484222325ULL) noexcept {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace gnp

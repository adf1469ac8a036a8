#pragma once
// The Genome concept: what the engine needs of a genome type G.
//
// - copyable (offspring are copies that operators change);
// - JSON round trip through nlohmann's ADL `to_json` / `from_json` (checkpoints);
// - a stable 64-bit `genome_hash(g)` that depends only on the genome's content, the same on
//   every run and machine (statistics count unique genomes with it);
// - `G::space_type`: the genome space, built from the config's `genome.params`, that draws random
//   genomes and that operators and problems consult (bounds, node library, sizes).

#include <bit>
#include <concepts>
#include <cstdint>
#include <cstring>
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

/// A 64-bit content hash folded a 64-bit word at a time: each word is xored in and the state
/// goes through splitmix64's finalizer, a bijection, so no two states collide on the next word.
/// Unique-genome counts hash every individual of every generation; byte-by-byte FNV-1a cost
/// about 30 cycles per coordinate of a real vector, this about 5.
class word_hash {
 public:
  void add(std::uint64_t word) noexcept { m_h = mix(m_h ^ word); }
  /// -0.0 and 0.0 hash alike (they are the same gene); NaNs by their bits.
  void add_double(double v) noexcept {
    if (v == 0.0) v = 0.0;
    add(std::bit_cast<std::uint64_t>(v));
  }
  /// The length first, then the bytes in words (the last one zero-padded).
  void add_bytes(const void* data, std::size_t size) noexcept {
    add(size);
    const auto* p = static_cast<const unsigned char*>(data);
    for (; size >= 8; size -= 8, p += 8) {
      std::uint64_t w;
      std::memcpy(&w, p, 8);
      add(w);
    }
    if (size > 0) {
      std::uint64_t w = 0;
      std::memcpy(&w, p, size);
      add(w);
    }
  }
  std::uint64_t value() const noexcept { return m_h; }

 private:
  static std::uint64_t mix(std::uint64_t x) noexcept {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    x ^= x >> 31;
    return x;
  }
  std::uint64_t m_h = 0x9e3779b97f4a7c15ULL;
};

}  // namespace gnp

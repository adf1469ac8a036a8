#pragma once
// Deterministic random streams.
//
// A run has one seed. Every random decision draws from its own stream, derived by hashing the
// seed with tags that say where the decision is made (generation, individual or episode index,
// and a purpose such as "vary"). Streams never share an engine, so the numbers an individual
// sees do not depend on thread scheduling or on how many other draws happened before.
//
// The engine is xoshiro256** seeded through SplitMix64. The distributions are our own, because
// the std:: ones differ between standard libraries: a 53-bit uniform double, Lemire's unbiased
// bounded integer, and a Box-Muller normal.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace gnp {

/// One SplitMix64 step: advances `state` and returns the next output.
std::uint64_t splitmix64(std::uint64_t& state) noexcept;

/// A stable 64-bit hash of a purpose string (FNV-1a), usable as a stream tag at compile time.
constexpr std::uint64_t tag(std::string_view purpose) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : purpose) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// Folds the seed and the tags into one 64-bit stream key. Order matters: (1, 2) != (2, 1).
std::uint64_t derive_key(std::uint64_t seed, std::initializer_list<std::uint64_t> tags) noexcept;

class rng {
 public:
  using result_type = std::uint64_t;

  /// A generator whose 256-bit state is expanded from `key` with SplitMix64.
  explicit rng(std::uint64_t key = 0) noexcept;

  /// The stream for (seed, tags...), e.g. `rng::stream(seed, {generation, index, tag("vary")})`.
  static rng stream(std::uint64_t seed, std::initializer_list<std::uint64_t> tags) noexcept {
    return rng(derive_key(seed, tags));
  }

  /// The next raw 64-bit output.
  std::uint64_t next() noexcept;
  std::uint64_t operator()() noexcept { return next(); }
  static constexpr std::uint64_t min() noexcept { return 0; }
  static constexpr std::uint64_t max() noexcept { return ~std::uint64_t{0}; }

  /// Uniform double in [0, 1) with 53 random bits.
  double uniform() noexcept;
  /// Uniform double in [lo, hi).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
  /// Unbiased integer in [0, n); n must be > 0.
  std::uint64_t below(std::uint64_t n) noexcept;
  /// Unbiased integer in [lo, hi], inclusive.
  std::int64_t between(std::int64_t lo, std::int64_t hi) noexcept;
  /// True with probability p.
  bool bernoulli(double p) noexcept { return uniform() < p; }
  /// Standard normal (mean 0, sd 1) by Box-Muller; each call consumes two uniforms.
  double normal() noexcept;
  double normal(double mean, double sd) noexcept { return mean + sd * normal(); }

  const std::array<std::uint64_t, 4>& state() const noexcept { return m_s; }
  void set_state(const std::array<std::uint64_t, 4>& s) noexcept { m_s = s; }

  friend bool operator==(const rng&, const rng&) = default;

 private:
  std::array<std::uint64_t, 4> m_s;
};

/// The state as a JSON array of four numbers, so a saved generator resumes exactly.
void to_json(nlohmann::json& j, const rng& r);
void from_json(const nlohmann::json& j, rng& r);

}  // namespace gnp

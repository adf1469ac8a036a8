#include "core/rng.hpp"

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp {

std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t derive_key(std::uint64_t seed, std::initializer_list<std::uint64_t> tags) noexcept {
  std::uint64_t state = seed;
  std::uint64_t key = splitmix64(state);
  for (const std::uint64_t t : tags) {
    // Mixing each tag through a full SplitMix64 round keeps nearby tuples (g, i) and (g, i+1)
    // from producing correlated keys.
    state = key ^ (t + 0x632be59bd9b4e019ULL);
    key = splitmix64(state);
  }
  return key;
}

rng::rng(std::uint64_t key) noexcept {
  std::uint64_t state = key;
  for (auto& word : m_s)
    word = splitmix64(state);
}

static inline std::uint64_t rotl(std::uint64_t x, int k) noexcept {
  return (x << k) | (x >> (64 - k));
}

std::uint64_t rng::next() noexcept {
  const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
  const std::uint64_t t = m_s[1] << 17;
  m_s[2] ^= m_s[0];
  m_s[3] ^= m_s[1];
  m_s[1] ^= m_s[2];
  m_s[0] ^= m_s[3];
  m_s[2] ^= t;
  m_s[3] = rotl(m_s[3], 45);
  return result;
}

double rng::uniform() noexcept {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

// __extension__ keeps -Wpedantic quiet about the GCC/Clang 128-bit type.
__extension__ using u128 = unsigned __int128;

std::uint64_t rng::below(std::uint64_t n) noexcept {
  // Lemire's multiply-and-reject: exact, and almost never loops.
  u128 m = static_cast<u128>(next()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<u128>(next()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

std::int64_t rng::between(std::int64_t lo, std::int64_t hi) noexcept {
  const auto span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  if (span == ~std::uint64_t{0}) return static_cast<std::int64_t>(next());
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + below(span + 1));
}

double rng::normal() noexcept {
  // 1 - u lies in (0, 1], so the logarithm is finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void to_json(nlohmann::json& j, const rng& r) {
  j = nlohmann::json::array();
  for (const auto w : r.state())
    j.push_back(w);
}

void from_json(const nlohmann::json& j, rng& r) {
  if (!j.is_array() || j.size() != 4) throw input_error("", "rng state must be 4 integers");
  std::array<std::uint64_t, 4> s{};
  for (std::size_t i = 0; i < 4; ++i) {
    if (!j[i].is_number_unsigned()) throw input_error(join_path("", i), "must be an integer");
    s[i] = j[i].get<std::uint64_t>();
  }
  r.set_state(s);
}

}  // namespace gnp

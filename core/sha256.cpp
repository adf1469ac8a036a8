#include "core/sha256.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#include <immintrin.h>
#endif

namespace gnp {

namespace {

constexpr std::array<std::uint32_t, 64> k_round = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

inline std::uint32_t rotr(std::uint32_t x, int n) {
  return (x >> n) | (x << (32 - n));
}

void compress_portable(std::uint32_t* h, const unsigned char* block) {
  std::array<std::uint32_t, 64> w{};
  for (int i = 0; i < 16; ++i)
    w[i] = (std::uint32_t{block[4 * i]} << 24) | (std::uint32_t{block[4 * i + 1]} << 16) |
           (std::uint32_t{block[4 * i + 2]} << 8) | std::uint32_t{block[4 * i + 3]};
  for (int i = 16; i < 64; ++i) {
    const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
    const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
    w[i] = w[i - 16] + s0 + w[i - 7] + s1;
  }
  std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
  for (int i = 0; i < 64; ++i) {
    const std::uint32_t s1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
    const std::uint32_t ch = (e & f) ^ (~e & g);
    const std::uint32_t t1 = hh + s1 + ch + k_round[i] + w[i];
    const std::uint32_t s0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
    const std::uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
    const std::uint32_t t2 = s0 + maj;
    hh = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  h[0] += a;
  h[1] += b;
  h[2] += c;
  h[3] += d;
  h[4] += e;
  h[5] += f;
  h[6] += g;
  h[7] += hh;
}

#if defined(__x86_64__) || defined(__i386__)
#define GNP_SHA256_X86 1
// The four-rounds-at-a-time instructions of the SHA extensions, with the message schedule in
// the same groups of four words: W[4t..4t+3] = msg2(msg1(W[t-4], W[t-3]) + W[4t-7..4t-4],
// W[t-1]) for t >= 4.
__attribute__((target("sha,sse4.1"))) void compress_sha_ni(std::uint32_t* h,
                                                           const unsigned char* block) {
  const __m128i byte_swap = _mm_set_epi64x(0x0c0d0e0f08090a0bULL, 0x0405060700010203ULL);
  __m128i tmp = _mm_loadu_si128(reinterpret_cast<const __m128i*>(h));         // DCBA
  __m128i state1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(h + 4));  // HGFE
  tmp = _mm_shuffle_epi32(tmp, 0xB1);                                         // CDAB
  state1 = _mm_shuffle_epi32(state1, 0x1B);                                   // EFGH
  __m128i state0 = _mm_alignr_epi8(tmp, state1, 8);                           // ABEF
  state1 = _mm_blend_epi16(state1, tmp, 0xF0);                                // CDGH
  const __m128i abef = state0, cdgh = state1;
  __m128i w[16];
  for (int t = 0; t < 16; ++t) {
    if (t < 4) {
      w[t] = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(block + 16 * t)),
                              byte_swap);
    } else {
      __m128i x = _mm_sha256msg1_epu32(w[t - 4], w[t - 3]);
      x = _mm_add_epi32(x, _mm_alignr_epi8(w[t - 1], w[t - 2], 4));
      w[t] = _mm_sha256msg2_epu32(x, w[t - 1]);
    }
    __m128i msg = _mm_add_epi32(
        w[t], _mm_loadu_si128(reinterpret_cast<const __m128i*>(k_round.data() + 4 * t)));
    state1 = _mm_sha256rnds2_epu32(state1, state0, msg);
    msg = _mm_shuffle_epi32(msg, 0x0E);
    state0 = _mm_sha256rnds2_epu32(state0, state1, msg);
  }
  state0 = _mm_add_epi32(state0, abef);
  state1 = _mm_add_epi32(state1, cdgh);
  tmp = _mm_shuffle_epi32(state0, 0x1B);        // FEBA
  state1 = _mm_shuffle_epi32(state1, 0xB1);     // DCHG
  state0 = _mm_blend_epi16(tmp, state1, 0xF0);  // DCBA
  state1 = _mm_alignr_epi8(state1, tmp, 8);     // HGFE
  _mm_storeu_si128(reinterpret_cast<__m128i*>(h), state0);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(h + 4), state1);
}

// CPUID directly: GCC's __builtin_cpu_supports knows "sha", clang 14's does not.
bool cpu_has_sha() noexcept {
  static const bool has = [] {
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (__get_cpuid(1, &a, &b, &c, &d) == 0 || (c & bit_SSE4_1) == 0) return false;
    if (__get_cpuid_count(7, 0, &a, &b, &c, &d) == 0) return false;
    return (b & (1u << 29)) != 0;  // CPUID.(EAX=7,ECX=0):EBX.SHA[bit 29]
  }();
  return has;
}
#endif

using compress_fn = void (*)(std::uint32_t*, const unsigned char*);

compress_fn best_compress() noexcept {
#ifdef GNP_SHA256_X86
  if (cpu_has_sha()) return compress_sha_ni;
#endif
  return compress_portable;
}

constexpr std::array<std::uint32_t, 8> initial_state = {
    0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};

std::string hex(const std::array<std::uint32_t, 8>& h) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string out(64, '0');
  for (std::size_t i = 0; i < 8; ++i)
    for (std::size_t k = 0; k < 8; ++k)
      out[8 * i + k] = digits[(h[i] >> (28 - 4 * k)) & 0xF];
  return out;
}

/// Pads the last `size` bytes of a message of `length` bytes (size < 64) into one or two final
/// blocks, compresses them and returns the digest.
std::string finish(std::array<std::uint32_t, 8>& h, const unsigned char* tail, std::size_t size,
                   std::uint64_t length, compress_fn compress) {
  std::array<unsigned char, 128> last{};
  std::memcpy(last.data(), tail, size);
  last[size] = 0x80;
  const std::size_t blocks = size + 9 <= 64 ? 1 : 2;
  const std::uint64_t bits = length * 8;
  for (std::size_t i = 0; i < 8; ++i)
    last[64 * blocks - 1 - i] = static_cast<unsigned char>(bits >> (8 * i));
  for (std::size_t b = 0; b < blocks; ++b)
    compress(h.data(), last.data() + 64 * b);
  return hex(h);
}

std::string digest(std::string_view data, compress_fn compress) {
  std::array<std::uint32_t, 8> h = initial_state;
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  std::size_t n = data.size();
  for (; n >= 64; n -= 64, p += 64)
    compress(h.data(), p);
  return finish(h, p, n, data.size(), compress);
}

}  // namespace

sha256_hasher::sha256_hasher() noexcept : m_state(initial_state) {}

void sha256_hasher::update(std::string_view data) noexcept {
  const compress_fn compress = best_compress();
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  std::size_t n = data.size();
  m_length += n;
  if (m_block_size > 0) {
    const std::size_t take = std::min(n, 64 - m_block_size);
    std::memcpy(m_block.data() + m_block_size, p, take);
    m_block_size += take;
    p += take;
    n -= take;
    if (m_block_size < 64) return;
    compress(m_state.data(), m_block.data());
    m_block_size = 0;
  }
  for (; n >= 64; n -= 64, p += 64)
    compress(m_state.data(), p);
  std::memcpy(m_block.data(), p, n);
  m_block_size = n;
}

std::string sha256_hasher::hex_digest() {
  return finish(m_state, m_block.data(), m_block_size, m_length, best_compress());
}

std::string sha256_hex(std::string_view data) {
  return digest(data, best_compress());
}

namespace detail {
bool sha256_uses_cpu_extensions() noexcept {
  return best_compress() != compress_portable;
}
std::string sha256_hex_portable(std::string_view data) {
  return digest(data, compress_portable);
}
}  // namespace detail

}  // namespace gnp

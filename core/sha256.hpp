#pragma once
// SHA-256 (FIPS 180-4): the fingerprint of resolved configs and the checksum of checkpoints,
// models and manifests. A checkpoint writer hashes every checkpoint it writes (tens of kilobytes
// many times a second in a fast run), so the compression uses the CPU's SHA extensions when it
// has them (x86 SHA-NI, detected at run time) and portable code otherwise; both give the same
// digest, and a test compares them.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace gnp {

/// Incremental hashing: `update` any number of times, then `hex_digest` once.
class sha256_hasher {
 public:
  sha256_hasher() noexcept;
  void update(std::string_view data) noexcept;
  /// Lower-case hex digest of everything given to `update`; the hasher is spent afterwards.
  std::string hex_digest();

 private:
  std::array<std::uint32_t, 8> m_state;
  std::array<unsigned char, 64> m_block{};
  std::size_t m_block_size = 0;
  std::uint64_t m_length = 0;
};

/// Lower-case hex digest of `data`.
std::string sha256_hex(std::string_view data);

namespace detail {
/// Whether the SHA extensions are used on this machine.
bool sha256_uses_cpu_extensions() noexcept;
/// `sha256_hex` with the portable compression only (tests compare the two).
std::string sha256_hex_portable(std::string_view data);
}  // namespace detail

}  // namespace gnp

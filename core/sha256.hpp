#pragma once
// SHA-256 (FIPS 180-4), used to fingerprint resolved configs in checkpoints so a run cannot be
// resumed with a config that differs from the one it started with. Not on any hot path.

#include <string>
#include <string_view>

namespace gnp {

/// Lower-case hex digest of `data`.
std::string sha256_hex(std::string_view data);

}  // namespace gnp

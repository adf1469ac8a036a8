#pragma once
// The program version, and the format versions of the files gnp writes.

namespace gnp {

const char* version_string() noexcept;

/// Bumped whenever a checkpoint written by this version could not be read by the previous one.
inline constexpr int checkpoint_format_version = 1;

}  // namespace gnp

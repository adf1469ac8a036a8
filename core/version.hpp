#pragma once
// The program version, and the format versions of the files gnp writes.

namespace gnp {

const char* version_string() noexcept;

/// Bumped whenever a checkpoint written by this version could not be read by the previous one.
/// Version 2 holds the length of stats.csv where version 1 held the whole statistics history;
/// version 3 adds `content_sha256`, the checksum of the file's own bytes (core/checkpoint.hpp).
inline constexpr int checkpoint_format_version = 3;
/// The oldest version this gnp still resumes from.
inline constexpr int checkpoint_oldest_readable_version = 1;

}  // namespace gnp

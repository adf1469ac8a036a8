#pragma once
// Island-run layout and manifests.
//
//   RUN/config.json                      the resolved config (with `islands`)
//   RUN/island-<i>/checkpoints/gen-N.*   island i's checkpoints, the standard format
//   RUN/island-<i>/stats.csv, timing.csv, best.json
//   RUN/checkpoints/manifest-NNNNNN.json the manifest of generation N
//   RUN/stats.csv                        every island's rows: island,generation,... sorted by
//                                        generation then island
//   RUN/best.json                        the best individual over all islands
//
// A manifest names the island checkpoint files of one generation and the migrations of that
// generation; island 0 writes it (atomically) only once every island's file of that generation
// is complete, so the newest manifest whose files all read back is a consistent point to
// resume all islands from.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gnp {

inline constexpr const char* island_manifest_format = "gnp-island-manifest";
/// Version 2 adds `content_sha256` (core/document_seal.hpp); version 1 manifests still read.
inline constexpr int island_manifest_version = 2;

std::filesystem::path island_directory(const std::filesystem::path& run, std::size_t index);

/// `manifest-000042.json`
std::string manifest_file_name(std::uint64_t generation);

/// Manifests of a run as (generation, path), oldest first.
std::vector<std::pair<std::uint64_t, std::filesystem::path>> list_manifests(
    const std::filesystem::path& run);

/// Writes the manifest of `generation` atomically and removes older manifests whose island files
/// are gone (retention removed them). `migrations`: one record per island (or null).
void write_manifest(const std::filesystem::path& run, std::uint64_t generation, std::size_t islands,
                    const std::string& config_hash, const std::string& checkpoint_format,
                    const nlohmann::json& migrations);

/// Whether `file` reads as a manifest whose content matches its checksum (version 1 manifests,
/// which have none, count as sealed).
bool manifest_is_sealed(const std::filesystem::path& file);

/// The point a resume continues from: the manifest and every island's checkpoint document.
struct island_resume_point {
  std::uint64_t generation = 0;
  std::filesystem::path manifest;
  std::vector<nlohmann::json> documents;  ///< by island
};

/// The newest manifest whose island files all read back with `config_hash`; older ones are
/// tried when a file is missing or corrupt (each skip is reported on `log` unless null).
/// Throws input_error when the manifest holds another number of islands than `islands`, when a
/// file is of another version or config, or when no manifest is usable.
island_resume_point find_resume_point(const std::filesystem::path& run, std::size_t islands,
                                      const std::string& config_hash, std::ostream* log);

/// RUN/stats.csv from the islands' stats.csv files, and RUN/best.json from their best.json.
void merge_island_results(const std::filesystem::path& run, std::size_t islands);

}  // namespace gnp

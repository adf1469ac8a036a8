#pragma once
// Helpers shared by `gnp run`, `gnp resume` and `gnp config`: the embedded default config and
// loading and resolving configs. Making and continuing run directories is
// soccer::run_or_resume (soccer/run_directory.hpp), which `gnp compare` shares.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace gnp::cli {

/// The default experiment compiled into the binary (the flagship config).
const char* embedded_default_config() noexcept;
/// Name of the file it was made from, for messages.
const char* embedded_default_config_name() noexcept;

/// Loads a config file, or the embedded default when `file` is empty; not yet resolved.
nlohmann::json load_config(const std::string& file);

/// Resolves a config, putting `where` (the file) in front of field errors.
nlohmann::json resolve_config_from(const nlohmann::json& raw, const std::string& where);

/// "runs/run-20261212-071500"
std::filesystem::path default_run_directory();

}  // namespace gnp::cli

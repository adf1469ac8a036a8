#pragma once
// Trained node models, trained once and reused: the `trained` controller (see below) names a
// training config instead of a model file, and gets its model from this cache.
//
// A model is keyed by the SHA-256 of its resolved training config (seed included), so the same
// config always means the same model, bit for bit (training is deterministic). Lookup order:
//   1. models trained or loaded earlier in this process;
//   2. `DIR/<controller>-<hash16>.json` when a cache directory is set (a run directory's
//      `models/`), checked against the full hash it records;
//   3. training, in this process; the result is kept in memory, and written to the cache
//      directory when one is set.
// `gnp run` resolves its config before the run directory exists, so it trains into memory and
// then calls `save_models(RUN/models)`; `gnp resume` and `gnp eval RUN` set `RUN/models` first
// and so skip training.
//
// The controller id `trained`:
//   {"id": "trained", "params": {"train": {...a gnp train config...}, "mode": "greedy"}}
// `mode` "learning" lets the node keep learning online during an evaluation (each evaluation
// starts again from the trained table: the learned changes live in the evaluation's copy).

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/trainer.hpp"

namespace gnp::control {

/// Where models are cached on disk (empty: memory only) and where training is reported (null:
/// silent). Process-wide; set by the command line before configs are resolved.
void set_model_cache_directory(const std::filesystem::path& dir);
void set_model_log(std::ostream* log);

/// The SHA-256 (hex) that keys a resolved training config.
std::string model_key(const train_config& config);

/// The model document for `config`: from memory, from the cache directory, or trained now.
nlohmann::json cached_model(const train_config& config);

/// Drops the models held in memory (the next lookup reads the cache directory or trains).
void forget_models();

/// Writes every model held in memory to `dir` (created when missing), atomically, skipping
/// files already there; returns the files written.
std::vector<std::filesystem::path> save_models(const std::filesystem::path& dir);

}  // namespace gnp::control

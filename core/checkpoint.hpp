#pragma once
// Checkpoints: one document per generation, `RUN/checkpoints/gen-NNNNNN.json` (or `.cbor`).
//
// A checkpoint holds the format name and version, the full resolved config and the SHA-256 of
// its identity, the generation, the evaluation count, the seed, the population, the best so far,
// the statistics history, the problem's state (trained node tables) and a `timing` object.
// Everything but `timing` is a deterministic function of the config and the seed.
//
// Files are written atomically; after each write the last `keep_last` and every `keep_every`-th
// are kept. Reading refuses a wrong format name or version and a config hash mismatch with an
// `input_error` naming the file and the field; a document that does not parse or lacks a field
// is reported as `corrupt_checkpoint`, so resume can skip it and fall back to an older one.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/stage.hpp"
#include "core/version.hpp"

namespace gnp {

inline constexpr const char* checkpoint_format_name = "gnp-checkpoint";

class corrupt_checkpoint : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct checkpoint_policy {
  int keep_last = 3;            ///< the newest ones always kept
  int keep_every = 0;           ///< also keep generations divisible by this; 0: none
  std::string format = "json";  ///< "json" or "cbor"
};

/// `gen-000042.json`
std::string checkpoint_file_name(std::uint64_t generation, const std::string& format);

/// The generation in a file name `<prefix>NNNNNN.<ext>` (six digits or more, ext one of
/// `extensions`), or nothing when the name has another form.
std::optional<std::uint64_t> generation_of_file_name(const std::string& file,
                                                     const std::string& prefix,
                                                     std::initializer_list<const char*> extensions);

/// Checkpoint files in `dir` as (generation, path), oldest first; ignores other files.
std::vector<std::pair<std::uint64_t, std::filesystem::path>> list_checkpoints(
    const std::filesystem::path& dir);

/// Writes `doc` as generation `generation` and applies the retention policy.
void write_checkpoint_document(const std::filesystem::path& dir, std::uint64_t generation,
                               const nlohmann::json& doc, const checkpoint_policy& policy);

/// Parses a checkpoint file and checks its format name, version and config hash.
/// Throws corrupt_checkpoint (unreadable, truncated, malformed) or input_error (wrong format or
/// version, config mismatch).
nlohmann::json read_checkpoint_document(const std::filesystem::path& file,
                                        const std::string& expected_config_hash);

/// The checkpoint document of an engine state; `resume_stage` is the pipeline index to continue at.
template <Genome G>
nlohmann::json make_checkpoint(const engine_state<G>& s, std::size_t resume_stage,
                               const nlohmann::json& timing) {
  nlohmann::json pop = nlohmann::json::array();
  for (const auto& ind : s.pop)
    pop.push_back(ind);
  nlohmann::json history = nlohmann::json::array();
  for (const auto& h : s.history)
    history.push_back(h);
  return {{"format", checkpoint_format_name},
          {"version", checkpoint_format_version},
          {"config", s.config},
          {"config_sha256", s.config_hash},
          {"seed", s.seed},
          {"generation", s.generation},
          {"evaluations", s.evaluations},
          {"next_id", s.next_id},
          {"resume_stage", resume_stage},
          {"population", pop},
          {"best", s.best ? nlohmann::json(*s.best) : nlohmann::json()},
          {"history", history},
          {"problem_state", s.problem_state},
          {"timing", timing}};
}

/// Restores the evolving part of an engine state; returns the resume stage index.
/// Throws corrupt_checkpoint when a field is missing or malformed.
template <Genome G>
std::size_t restore_checkpoint(const nlohmann::json& doc, engine_state<G>& s) {
  const char* field = "generation";
  try {
    s.generation = doc.at("generation").get<std::uint64_t>();
    field = "evaluations";
    s.evaluations = doc.at("evaluations").get<std::uint64_t>();
    field = "next_id";
    s.next_id = doc.at("next_id").get<std::uint64_t>();
    field = "population";
    s.pop.clear();
    for (const auto& j : doc.at("population"))
      s.pop.push_back(j.get<individual<G>>());
    if (s.pop.size() != s.population_size)
      throw corrupt_checkpoint("population: holds " + std::to_string(s.pop.size()) +
                               " individuals, the config says " +
                               std::to_string(s.population_size));
    field = "best";
    s.best.reset();
    if (!doc.at("best").is_null()) s.best = doc.at("best").get<individual<G>>();
    field = "history";
    s.history = doc.at("history").get<std::vector<generation_stats>>();
    field = "problem_state";
    s.problem_state = doc.at("problem_state");
    field = "resume_stage";
    return doc.at("resume_stage").get<std::size_t>();
  } catch (const corrupt_checkpoint&) {
    throw;
  } catch (const std::exception& e) {
    throw corrupt_checkpoint(std::string(field) + ": " + e.what());
  }
}

}  // namespace gnp

// Checkpoints, as `gnp resume DIR` reads them: the run directory is the checkpoint with its own
// config as config.json (what a run leaves). The config is resolved and its identity hashed
// (resolve_config, config_identity_hash), the file read and checked (read_checkpoint_document:
// format, version, config hash, checksum, generation against the file name), and the run resumed
// in memory (make_experiment, experiment::resume): the population, best individual, statistics
// and counters restored through the genome decoders (gnp graphs, real vectors), then one more
// generation run on them when the experiment is small enough to keep the fuzzer fast.
//
// The input's checksum is recomputed before it is read, as an edit by hand that recomputes it
// would get past the check (checkpoints of format version 2 have none at all): otherwise
// nearly every mutation would stop at the checksum and the decoders behind it would go untried.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "control/model_store.hpp"
#include "core/checkpoint.hpp"
#include "core/experiment.hpp"
#include "fuzz/fuzz_input.hpp"
#include "fuzz/training_budget.hpp"

namespace {

// The encodings of the top-level `content_sha256` key and the start of its value: JSON text, or
// CBOR (a text string of 14 bytes, then one of 64 with a one-byte length).
std::string checksum_prefix(bool cbor) {
  const std::string key = gnp::checkpoint_checksum_key;
  if (!cbor) return "\"" + key + "\":\"";
  return std::string(1, static_cast<char>(0x60 + key.size())) + key + static_cast<char>(0x78) +
         static_cast<char>(64);
}

void reseal(std::string& bytes, bool cbor) {
  const std::string prefix = checksum_prefix(cbor);
  const std::size_t at = bytes.find(prefix);
  if (at == std::string::npos) return;
  const std::size_t value = at + prefix.size();
  const std::size_t end = value + gnp::checkpoint_checksum_placeholder().size();
  if (end > bytes.size() || (!cbor && (end == bytes.size() || bytes[end] != '"'))) return;
  bytes.replace(value, end - value, gnp::checkpoint_checksum_placeholder());
  gnp::seal_checkpoint(bytes, cbor ? "cbor" : "json");
}

std::uint64_t unsigned_or(const nlohmann::json& j, const char* key, std::uint64_t fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number_unsigned() ? it->get<std::uint64_t>() : fallback;
}

// One more generation costs about population x episodes x steps; bigger experiments are only
// read and restored.
bool small_enough(const nlohmann::json& resolved) {
  if (unsigned_or(resolved, "population_size", 0) > 16) return false;
  const nlohmann::json& problem = resolved.at("problem");
  if (problem.at("id") != "soccer") return true;
  const nlohmann::json& p = problem.at("params");
  const std::uint64_t steps = unsigned_or(p.at("episode"), "steps", 0);
  return unsigned_or(p, "episodes", 0) * steps <= 120 && steps <= 120;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  const bool cbor = first != std::string::npos && bytes[first] != '{';
  reseal(bytes, cbor);
  // The harness's own look at the document, for its config and generation; nlohmann throws
  // for some CBOR (a declared length no array can have) even when asked not to.
  nlohmann::json doc;
  try {
    doc = cbor ? nlohmann::json::from_cbor(bytes, true, false)
               : nlohmann::json::parse(bytes, nullptr, false);
  } catch (const nlohmann::json::exception&) {
  }
  const std::uint64_t generation = doc.is_object() ? unsigned_or(doc, "generation", 0) : 0;
  const std::filesystem::path file =
      gnp::fuzz::input_file(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(),
                            gnp::checkpoint_file_name(generation, cbor ? "cbor" : "json"));
  gnp::fuzz::refusing([&] {
    nlohmann::json resolved;
    if (doc.is_object() && doc.contains("config")) {
      // Resuming trains the trained nodes of the library.
      if (gnp::fuzz::training_steps(doc["config"]) > gnp::fuzz::max_training_steps) return;
      resolved = gnp::resolve_config(doc["config"]);
    }
    const std::string hash = resolved.is_null() ? "" : gnp::config_identity_hash(resolved);
    try {
      const nlohmann::json checkpoint = gnp::read_checkpoint_document(file, hash);
      gnp::control::model_store models;
      gnp::run_request request;
      request.models = &models;
      request.threads = 1;
      request.settings.quiet = true;
      // Restored, and then stopped at once (`gnp resume DIR --generations G+1`) or after one
      // more generation; `stop` is not part of the experiment's identity.
      resolved["stop"]["generations"] = small_enough(resolved) ? generation + 2 : generation + 1;
      resolved["stop"]["max_seconds"] = 0;
      gnp::make_experiment(resolved)->resume(checkpoint, request);
    } catch (const gnp::corrupt_checkpoint& e) {
      // What resume sets aside, falling back to an older checkpoint.
      gnp::fuzz::report_refusal(e.what());
    }
  });
  std::filesystem::remove(file);
  return 0;
}

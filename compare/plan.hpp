#pragma once
// The plan of a suite: one method-seed per method and seed, each with the inputs that make its
// result and their SHA-256. A method-seed is finished when OUT/methods/<name>/seed-<s>/test.json
// was written from inputs with the same hash; one whose inputs changed (its config, the seed,
// the overrides or quick patches, the scoring problem, the test) is made again.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/compare_config.hpp"

namespace gnp::compare {

/// The format name of a method-seed's test.json.
inline constexpr const char* test_format = "gnp.compare-test";

struct method_seed {
  const compare_method* method = nullptr;
  std::uint64_t seed = 0;
  bool first_seed = false;  ///< traces are drawn for the first seed only
  std::filesystem::path dir;
  nlohmann::json inputs;  ///< what makes the result
  std::string key;        ///< SHA-256 of `inputs`
};

/// The config a method-seed runs, not yet resolved: controller methods their controller; the
/// others their config file with `seed` set to `seed`, the overrides' merge patch and, with the
/// quick profile, its merge patches (an evolution config also loses its `after_run` steps, and
/// its trained nodes get the quick `node_training` patch).
nlohmann::json method_config(const compare_config& config, const compare_method& method,
                             std::uint64_t seed);

/// plan[i][j]: method i, seed j; directories under `out`/methods.
std::vector<std::vector<method_seed>> make_plan(const compare_config& config,
                                                const std::filesystem::path& out);

/// True when the method-seed's test.json and timing.json were written from its inputs.
bool finished(const method_seed& ms);

/// A JSON file's document, or null when it is missing or does not parse.
nlohmann::json read_if_valid(const std::filesystem::path& file);

}  // namespace gnp::compare

#include "compare/plan.hpp"

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/sha256.hpp"
#include "soccer/trained_nodes.hpp"

namespace gnp::compare {

using nlohmann::json;
namespace fs = std::filesystem;

json method_config(const compare_config& c, const compare_method& m, std::uint64_t seed) {
  if (m.kind == method_kind::controller) return m.controller;
  json raw = read_json_file(m.config);
  raw["seed"] = seed;
  if (m.kind == method_kind::train) {
    raw.merge_patch(c.overrides.at("train"));
    if (c.quick_applied) raw.merge_patch(c.quick.at("train"));
    return raw;
  }
  raw.erase("after_run");
  raw.merge_patch(c.overrides.at("evolve"));
  if (c.quick_applied) {
    raw.merge_patch(c.quick.at("evolve"));
    raw = soccer::patch_node_training(std::move(raw), c.quick.at("node_training"));
  }
  return raw;
}

std::vector<std::vector<method_seed>> make_plan(const compare_config& c, const fs::path& out) {
  std::vector<std::vector<method_seed>> plan(c.methods.size());
  json episodes = c.test_episodes ? json(*c.test_episodes) : json(nullptr);
  for (std::size_t i = 0; i < c.methods.size(); ++i)
    for (std::size_t j = 0; j < c.seeds.size(); ++j) {
      method_seed ms;
      ms.method = &c.methods[i];
      ms.seed = c.seeds[j];
      ms.first_seed = j == 0;
      ms.dir = out / "methods" / c.methods[i].name / ("seed-" + std::to_string(c.seeds[j]));
      ms.inputs = {{"kind", kind_name(c.methods[i].kind)},
                   {"config", method_config(c, c.methods[i], c.seeds[j])},
                   {"seed", c.seeds[j]},
                   {"scoring", c.scoring_problem},
                   {"scenarios", c.scenarios},
                   {"test_episodes", episodes},
                   {"traces", ms.first_seed ? json(c.traces) : json::array()}};
      ms.key = sha256_hex(ms.inputs.dump());
      plan[i].push_back(std::move(ms));
    }
  return plan;
}

json read_if_valid(const fs::path& file) {
  if (!fs::exists(file)) return nullptr;
  try {
    return read_json_file(file);
  } catch (const input_error&) {
    return nullptr;
  }
}

bool finished(const method_seed& ms) {
  const json t = read_if_valid(ms.dir / "test.json");
  return t.is_object() && t.value("format", "") == test_format &&
         t.value("inputs_sha256", "") == ms.key && fs::exists(ms.dir / "timing.json");
}

}  // namespace gnp::compare

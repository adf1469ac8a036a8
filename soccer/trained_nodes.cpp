#include "soccer/trained_nodes.hpp"

#include <string>

#include "core/experiment.hpp"
#include "core/rng.hpp"

namespace gnp::soccer {

std::uint64_t node_training_seed(std::uint64_t run_seed, std::string_view name) noexcept {
  return derive_key(run_seed, {tag("soccer.node_training"), tag(name)}) >> 32;
}

namespace {

// The `train` object of a library entry's trained controller, or null.
nlohmann::json* inline_training(nlohmann::json& entry) {
  if (!entry.is_object() || entry.value("id", "") != "controller") return nullptr;
  const auto params = entry.find("params");
  if (params == entry.end() || !params->is_object()) return nullptr;
  const auto controller = params->find("controller");
  if (controller == params->end() || !controller->is_object() ||
      controller->value("id", "") != "trained")
    return nullptr;
  const auto trained = controller->find("params");
  if (trained == controller->end() || !trained->is_object()) return nullptr;
  const auto train = trained->find("train");
  return train != trained->end() && train->is_object() ? &*train : nullptr;
}

}  // namespace

void for_each_node_training(nlohmann::json& config,
                            const std::function<void(nlohmann::json&, const std::string&)>& f) {
  if (!config.is_object() || !config.contains("genome") || !config["genome"].is_object()) return;
  nlohmann::json& genome = config["genome"];
  if (!genome.contains("params") || !genome["params"].is_object()) return;
  nlohmann::json& params = genome["params"];
  if (!params.contains("library") || !params["library"].is_array()) return;
  for (nlohmann::json& entry : params["library"]) {
    nlohmann::json* train = inline_training(entry);
    if (train == nullptr) continue;
    f(*train, entry.contains("name") && entry.at("name").is_string()
                  ? entry.at("name").get<std::string>()
                  : std::string("controller"));
  }
}

nlohmann::json patch_node_training(nlohmann::json config, const nlohmann::json& patch) {
  for_each_node_training(
      config, [&](nlohmann::json& train, const std::string&) { train.merge_patch(patch); });
  return config;
}

nlohmann::json derive_node_training_seeds(nlohmann::json config, std::uint64_t run_seed) {
  for_each_node_training(config, [&](nlohmann::json& train, const std::string& name) {
    if (!train.contains("seed")) train["seed"] = node_training_seed(run_seed, name);
  });
  return config;
}

namespace {
[[maybe_unused]] const bool trained_nodes_registered = [] {
  add_config_preparer("gnp", derive_node_training_seeds);
  return true;
}();
}  // namespace

}  // namespace gnp::soccer

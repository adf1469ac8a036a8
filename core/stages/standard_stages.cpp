#include "core/stages/standard_stages.hpp"

namespace gnp {

checkpoint_policy checkpoint_policy_from(const nlohmann::json& config) {
  const auto& c = config.at("checkpoint");
  checkpoint_policy p;
  p.keep_last = static_cast<int>(c.at("keep_last").get<long long>());
  p.keep_every = static_cast<int>(c.at("keep_every").get<long long>());
  p.format = c.at("format").get<std::string>();
  // Configs resolved before the field existed lack it and mean every generation.
  p.every = c.contains("every") ? static_cast<int>(c.at("every").get<long long>()) : 1;
  // Configs resolved before `coalesce` existed wait for every write, as then. An island run
  // always does: each manifest names every island's checkpoint of one generation.
  p.coalesce =
      c.contains("coalesce") && c.at("coalesce").get<bool>() && !config.contains("islands");
  p.min_interval_s = c.contains("min_interval") ? c.at("min_interval").get<double>() : 0.0;
  return p;
}

}  // namespace gnp

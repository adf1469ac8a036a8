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
  return p;
}

}  // namespace gnp

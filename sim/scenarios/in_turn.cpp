#include "sim/scenarios/in_turn.hpp"

#include <string>
#include <utility>

#include "core/error.hpp"

namespace gnp::sim {

in_turn_scenario::in_turn_scenario(std::vector<scenario_ptr> parts) : m_parts(std::move(parts)) {
  if (m_parts.empty()) throw input_error("parts", "needs at least one scenario");
}

const scenario& in_turn_scenario::for_episode(std::uint64_t seed,
                                              std::uint64_t episode_index) const {
  return m_parts[episode_index % m_parts.size()]->for_episode(seed, episode_index);
}

start_state in_turn_scenario::start(std::uint64_t seed, std::uint64_t episode_index) const {
  return for_episode(seed, episode_index).start(seed, episode_index);
}

ball_state in_turn_scenario::respawn(gnp::rng& r, const robot_state& robot) const {
  const auto k = static_cast<std::size_t>(r.uniform() * static_cast<double>(m_parts.size()));
  return m_parts[k < m_parts.size() ? k : m_parts.size() - 1]->respawn(r, robot);
}

namespace {

[[maybe_unused]] const bool in_turn_scenario_registered = [] {
  scenario_registry().add(
      {"in-turn",
       "episode i wholly from part i mod n, its start and every respawn: "
       "{\"parts\": [s1, s2, ...]}",
       gnp::schema().any("parts", nullptr, "the scenarios, taken in turn by episode"),
       [](const nlohmann::json& p, const world_def& w) -> scenario_ptr {
         std::vector<scenario_ptr> parts;
         const auto& list = p.at("parts");
         for (std::size_t i = 0; i < list.size(); ++i)
           parts.push_back(scenario_registry().create(list[i], join_path("parts", i), w));
         return std::make_unique<in_turn_scenario>(std::move(parts));
       },
       [](nlohmann::json p, const std::string& path) {
         const std::string parts_path = join_path(path, "parts");
         auto& list = p.at("parts");
         if (!list.is_array() || list.empty())
           throw input_error(parts_path, "must be a non-empty array of scenarios");
         for (std::size_t i = 0; i < list.size(); ++i) {
           const std::string part_path = join_path(parts_path, i);
           // Checked before resolving it: nesting would make resolution recurse without bound.
           if (parse_plugin_ref(list[i], part_path).id == "in-turn")
             throw input_error(part_path, "cannot itself be 'in-turn'");
           list[i] = scenario_registry().resolve(list[i], part_path);
         }
         return p;
       }});
  return true;
}();

}  // namespace

}  // namespace gnp::sim

#include "sim/scenarios/mixed.hpp"

#include <string>
#include <utility>

#include "core/error.hpp"

namespace gnp::sim {

mixed_scenario::mixed_scenario(std::vector<part> parts) : m_parts(std::move(parts)) {
  if (m_parts.empty()) throw input_error("parts", "needs at least one scenario");
  double sum = 0.0;
  for (const auto& p : m_parts) {
    sum += p.weight;
    m_cumulative.push_back(sum);
  }
  if (!(sum > 0.0)) throw input_error("parts", "needs a positive weight");
}

const scenario& mixed_scenario::pick(gnp::rng& r) const {
  const double u = r.uniform() * m_cumulative.back();
  for (std::size_t i = 0; i < m_parts.size(); ++i)
    if (u < m_cumulative[i]) return *m_parts[i].scenario;
  // u can round up to the total; the last part with a weight takes it.
  for (std::size_t i = m_parts.size(); i-- > 0;)
    if (m_parts[i].weight > 0.0) return *m_parts[i].scenario;
  return *m_parts.back().scenario;
}

start_state mixed_scenario::start(std::uint64_t seed, std::uint64_t episode_index) const {
  gnp::rng r = gnp::rng::stream(seed, {episode_index, gnp::tag("mixed")});
  return pick(r).start(seed, episode_index);
}

ball_state mixed_scenario::respawn(gnp::rng& r, const robot_state& robot) const {
  return pick(r).respawn(r, robot);
}

namespace {

const gnp::schema& part_schema() {
  static const gnp::schema s = gnp::schema()
                                   .any("scenario", nullptr, "a scenario {id, params}")
                                   .number("weight", 1.0, 0.0, {}, "relative frequency");
  return s;
}

[[maybe_unused]] const bool mixed_scenario_registered = [] {
  scenario_registry().add(
      {"mixed",
       "each start and each respawn from one of several scenarios, drawn by weight: "
       "{\"parts\": [{\"scenario\": s, \"weight\": w}, ...]}",
       gnp::schema().any("parts", nullptr, "the scenarios and their weights"),
       [](const nlohmann::json& p, const world_def& w) -> scenario_ptr {
         std::vector<mixed_scenario::part> parts;
         const auto& list = p.at("parts");
         for (std::size_t i = 0; i < list.size(); ++i) {
           const std::string path = join_path("parts", i);
           parts.push_back(
               {scenario_registry().create(list[i].at("scenario"), join_path(path, "scenario"), w),
                list[i].at("weight").get<double>()});
         }
         return std::make_unique<mixed_scenario>(std::move(parts));
       },
       [](nlohmann::json p, const std::string& path) {
         const std::string parts_path = join_path(path, "parts");
         const auto& list = p.at("parts");
         if (!list.is_array() || list.empty())
           throw input_error(parts_path, "must be a non-empty array of {scenario, weight}");
         nlohmann::json out = nlohmann::json::array();
         for (std::size_t i = 0; i < list.size(); ++i) {
           const std::string part_path = join_path(parts_path, i);
           nlohmann::json part = part_schema().resolve(list[i], part_path);
           if (part.at("scenario").is_null())
             throw input_error(join_path(part_path, "scenario"), "is required");
           const std::string scenario_path = join_path(part_path, "scenario");
           // Checked before resolving it: nesting would make resolution recurse without bound.
           if (parse_plugin_ref(part.at("scenario"), scenario_path).id == "mixed")
             throw input_error(scenario_path, "cannot itself be 'mixed'");
           part["scenario"] = scenario_registry().resolve(part.at("scenario"), scenario_path);
           out.push_back(std::move(part));
         }
         p["parts"] = std::move(out);
         return p;
       }});
  return true;
}();

}  // namespace

}  // namespace gnp::sim

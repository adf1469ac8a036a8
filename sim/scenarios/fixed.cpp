#include "sim/scenarios/fixed.hpp"

namespace gnp::sim {

fixed_scenario::fixed_scenario(const world_def& world, const start_state& s)
    : m_place(world, 0.05, 0.3), m_start(s) {}

namespace {
[[maybe_unused]] const bool fixed_scenario_registered = [] {
  gnp::param_spec start;
  start.name = "start";
  start.type = gnp::param_type::object;
  start.doc = "the start: {robot: {x_m, y_m, heading_deg}, ball: {x_m, y_m, vx_mps, vy_mps}}";
  start.required = true;
  scenario_registry().add(
      {"fixed", "every episode from one given start (the contents of a start file)",
       gnp::schema({start}), [](const nlohmann::json& p, const world_def& w) -> scenario_ptr {
         return std::make_unique<fixed_scenario>(w, start_from_json(p.at("start"), w, "start"));
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::sim

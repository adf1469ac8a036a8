#include "control/flc_pursuit_avoid.hpp"

#include "control/shipped_systems.hpp"

namespace gnp::control {

flc_pursuit_avoid::flc_pursuit_avoid(const fuzzy::system& pursuit, const std::string& pursuit_where,
                                     const fuzzy::system& avoid, const std::string& avoid_where,
                                     const fuzzy::system& arbiter, const std::string& arbiter_where)
    : m_pursuit(pursuit, pursuit_where),
      m_avoid(avoid, avoid_where),
      m_arbiter(arbiter, arbiter_where),
      m_pursuit_steer(m_pursuit.output_index("steering")),
      m_pursuit_speed(m_pursuit.output_index("speed")),
      m_avoid_steer(m_avoid.output_index("steering")),
      m_avoid_speed(m_avoid.output_index("speed")),
      m_steer_weight(m_arbiter.output_index("steer_weight")),
      m_speed_weight(m_arbiter.output_index("speed_weight")) {}

namespace {

fuzzy::system load(const nlohmann::json& p, const char* key) {
  const std::string path = p.at(key).get<std::string>();
  try {
    return load_fuzzy_system(path);
  } catch (const input_error& e) {
    throw input_error(key, e.what());
  }
}

[[maybe_unused]] const bool flc_pursuit_avoid_registered = [] {
  sim::controller_registry().add(
      {"flc-pursuit-avoid",
       "fuzzy ball pursuit with wall avoidance: pursuit and avoidance systems blended by a fuzzy "
       "arbitration on wall distance, wall angle and ball distance",
       gnp::schema()
           .string("pursuit", "configs/fuzzy/flc-pursuit.fll", {}, "pursuit system file")
           .string("avoid", "configs/fuzzy/flc-avoid.fll", {}, "wall-avoidance system file")
           .string("arbiter", "configs/fuzzy/flc-arbiter.fll", {},
                   "arbitration system file (outputs steer_weight and speed_weight in [0, 1])"),
       [](const nlohmann::json& p) -> sim::controller_ptr {
         const fuzzy::system pursuit = load(p, "pursuit");
         const fuzzy::system avoid = load(p, "avoid");
         const fuzzy::system arbiter = load(p, "arbiter");
         try {
           return std::make_unique<flc_pursuit_avoid>(pursuit, p.at("pursuit").get<std::string>(),
                                                      avoid, p.at("avoid").get<std::string>(),
                                                      arbiter, p.at("arbiter").get<std::string>());
         } catch (const input_error& e) {
           throw input_error("", e.what());
         }
       }});
  return true;
}();

}  // namespace
}  // namespace gnp::control

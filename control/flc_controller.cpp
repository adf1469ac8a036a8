#include "control/flc_controller.hpp"

#include "control/shipped_systems.hpp"

namespace gnp::control {

flc_controller::flc_controller(const fuzzy::system& s, const std::string& where)
    : m_system(s, where),
      m_steer(m_system.output_index("steering")),
      m_speed(m_system.output_index("speed")) {}

namespace {

void add(const char* id, const char* doc, const char* default_system) {
  sim::controller_registry().add(
      {id, doc,
       gnp::schema().string("system", default_system, {},
                            "fuzzy system file (FLL or JSON) with steering and speed outputs"),
       [](const nlohmann::json& p) -> sim::controller_ptr {
         const std::string path = p.at("system").get<std::string>();
         try {
           return std::make_unique<flc_controller>(load_fuzzy_system(path), path);
         } catch (const input_error& e) {
           throw input_error("system", e.what());
         }
       }});
}

[[maybe_unused]] const bool registered = [] {
  add("flc-pursuit",
      "hand-calibrated fuzzy ball pursuit: steering and speed from the ball angle and distance",
      "configs/fuzzy/flc-pursuit.fll");
  add("flc-avoid",
      "hand-calibrated fuzzy wall avoidance: steering and speed from the nearest wall's angle and "
      "distance",
      "configs/fuzzy/flc-avoid.fll");
  return true;
}();

}  // namespace
}  // namespace gnp::control

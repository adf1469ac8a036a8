#include "sim/controllers/idle.hpp"

namespace gnp::sim {
namespace {
[[maybe_unused]] const bool idle_controller_registered = [] {
  controller_registry().add(
      {"idle", "both wheels stopped", gnp::schema(), [](const nlohmann::json&) -> controller_ptr {
         return std::make_unique<idle_controller>();
       }});
  return true;
}();
}  // namespace
}  // namespace gnp::sim

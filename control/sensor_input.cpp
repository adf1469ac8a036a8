#include "control/sensor_input.hpp"

#include <array>
#include <utility>

#include "core/error.hpp"

namespace gnp::control {
namespace {
constexpr std::array<std::pair<std::string_view, sensor>, 7> k_sensors{{
    {"ball_angle", sensor::ball_angle},
    {"ball_distance", sensor::ball_distance},
    {"wall_angle", sensor::wall_angle},
    {"wall_distance", sensor::wall_distance},
    {"wall_clearance", sensor::wall_clearance},
    {"heading", sensor::heading},
    {"speed", sensor::speed},
}};
}  // namespace

std::optional<sensor> parse_sensor(std::string_view name) noexcept {
  for (const auto& [n, s] : k_sensors)
    if (n == name) return s;
  return std::nullopt;
}

std::string_view to_string(sensor s) noexcept {
  for (const auto& [n, v] : k_sensors)
    if (v == s) return n;
  return "?";
}

std::string sensor_names() {
  std::string out;
  for (const auto& [n, s] : k_sensors)
    out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::vector<sensor> bind_inputs(const fuzzy::system& s, const std::string& where) {
  std::vector<sensor> out;
  for (const auto& in : s.inputs) {
    const auto bound = parse_sensor(in.name);
    if (!bound)
      throw input_error(where,
                        "InputVariable " + in.name + ": not a sensor; known: " + sensor_names());
    out.push_back(*bound);
  }
  return out;
}

}  // namespace gnp::control

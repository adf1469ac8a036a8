#pragma once
// Sensor inputs of the fuzzy systems: an input variable of a controller's FLL file is bound, by
// its name, to one field of the observation.
//
//   name             observation field           unit
//   ball_angle       ball_angle_deg              degrees, (-180, 180], CCW +
//   ball_distance    ball_distance_m             m, robot centre to ball centre
//   wall_angle       wall_angle_deg              degrees, direction of the nearest wall
//   wall_distance    wall_distance_m             m, robot centre to the nearest wall line
//   wall_clearance   wall_clearance_m            m, robot body to the nearest wall
//   heading          heading_deg                 degrees, field frame
//   speed            speed_mps                   m/s, forward speed

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/system.hpp"
#include "sim/observation.hpp"

namespace gnp::control {

enum class sensor : std::uint8_t {
  ball_angle,
  ball_distance,
  wall_angle,
  wall_distance,
  wall_clearance,
  heading,
  speed,
};

/// The sensor called `name` (see the table above), or nothing.
std::optional<sensor> parse_sensor(std::string_view name) noexcept;
std::string_view to_string(sensor s) noexcept;
/// Every sensor name, comma separated, for messages.
std::string sensor_names();

/// The value of sensor `s` in `obs`, in the unit of the table above.
inline double read_sensor(sensor s, const sim::observation& obs) noexcept {
  switch (s) {
    case sensor::ball_angle:
      return obs.ball_angle_deg;
    case sensor::ball_distance:
      return obs.ball_distance_m;
    case sensor::wall_angle:
      return obs.wall_angle_deg;
    case sensor::wall_distance:
      return obs.wall_distance_m;
    case sensor::wall_clearance:
      return obs.wall_clearance_m;
    case sensor::heading:
      return obs.heading_deg;
    case sensor::speed:
      return obs.speed_mps;
  }
  return 0.0;
}

/// The sensor of every input variable of `s`, in order. Throws `gnp::input_error` at
/// `where` (a file name) for an input whose name is not a sensor.
std::vector<sensor> bind_inputs(const fuzzy::system& s, const std::string& where);

}  // namespace gnp::control

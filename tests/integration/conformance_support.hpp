#pragma once
// What the conformance suites of tests/integration share: random observations anywhere in the
// field's ranges and past them, random commands, the unknown-parameter check, test names of
// plug-in ids, and commands printed as numbers in failure messages.

#include <cctype>
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "sim/command.hpp"
#include "sim/observation.hpp"

namespace gnp::sim {
inline void PrintTo(const command& c, std::ostream* os) {
  *os << (c.mode == command_mode::wheels ? "wheels(" : "steer(")
      << (c.mode == command_mode::wheels ? c.left_mps : c.speed_mps) << ", "
      << (c.mode == command_mode::wheels ? c.right_mps : c.steer_deg) << ")";
}
}  // namespace gnp::sim

namespace gnp::conformance {

inline sim::observation random_observation(rng& r, std::uint64_t step) {
  sim::observation o;
  o.step = step;
  o.time_s = static_cast<double>(step) / 60.0;
  o.ball_angle_deg = r.uniform(-180.0, 180.0);
  o.ball_distance_m = r.uniform(0.0, 2.5);
  o.wall_angle_deg = r.uniform(-180.0, 180.0);
  o.wall_distance_m = r.uniform(0.0, 0.8);
  o.wall_clearance_m = r.uniform(0.0, 0.7);
  o.heading_deg = r.uniform(-360.0, 360.0);
  o.speed_mps = r.uniform(-1.5, 1.5);
  o.turn_rate_dps = r.uniform(-900.0, 900.0);
  o.robot_x_m = r.uniform(-0.1, 1.6);
  o.robot_y_m = r.uniform(-0.1, 1.4);
  o.ball_x_m = r.uniform(0.0, 1.5);
  o.ball_y_m = r.uniform(0.0, 1.3);
  o.events.ball_reached = r.uniform() < 0.05;
  o.events.wall_contact = r.uniform() < 0.05;
  return o;
}

inline sim::command random_command(rng& r) {
  return r.uniform() < 0.5 ? sim::command::wheels(r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0))
                           : sim::command::steer(r.uniform(-1.0, 1.0), r.uniform(-20.0, 20.0));
}

/// Building `spec` (an id, or {id, params}) of `reg` (with the factory's further `args`) with a
/// parameter it does not have fails, naming the parameter under `where`.
template <class Registry, class... Args>
void refuses_an_unknown_parameter(const Registry& reg, nlohmann::json spec,
                                  const std::string& where, const Args&... args) {
  if (spec.is_string()) {
    nlohmann::json object = nlohmann::json::object();
    object["id"] = spec.get<std::string>();
    object["params"] = nlohmann::json::object();
    spec = std::move(object);
  }
  spec["params"]["no_such_parameter"] = 1;
  const std::string id = spec.at("id").get<std::string>();
  try {
    (void)reg.create(spec, where, args...);
    ADD_FAILURE() << id << " accepted a parameter it does not have";
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), where + ".params.no_such_parameter") << id << ": " << e.what();
  }
}

/// A registered id as a test name (GoogleTest allows letters, digits and '_' only).
inline std::string id_test_name(const std::string& id) {
  std::string name = id;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

/// The test-name generator of a suite instantiated over registered ids.
inline std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  return id_test_name(info.param);
}

}  // namespace gnp::conformance

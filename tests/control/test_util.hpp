#pragma once
// Helpers shared by the control tests: building registered plug-ins and pooled metrics.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace gnp::control::test {

struct totals {
  std::uint64_t balls = 0;
  std::uint64_t close = 0;
  std::uint64_t contacts = 0;
  double mean_abs_angle_deg = 0.0;
  double mean_speed_mps = 0.0;
};

/// `episodes` episodes of 1200 steps (continuous pursuit) of `ctrl` on `scenario`, seed 1.
inline totals run(const sim::controller& ctrl, const std::string& scenario,
                  std::uint64_t episodes = 20) {
  const sim::world_def world;
  sim::episode_options opt;
  opt.steps = 1200;
  const auto sc = sim::scenario_registry().create(scenario, "scenario", world);
  const auto all = sim::run_episodes(world, opt, *sc, ctrl, 1, 0, episodes, 1);
  totals t;
  double angle = 0.0, steps = 0.0, distance = 0.0;
  for (const auto& m : all) {
    t.balls += m.balls_reached;
    t.close += m.close_to_wall_steps;
    t.contacts += m.wall_contacts;
    angle += m.abs_ball_angle_sum_deg;
    steps += static_cast<double>(m.steps);
    distance += m.distance_m;
  }
  t.mean_abs_angle_deg = angle / steps;
  t.mean_speed_mps = distance / (steps * world.dt_s);
  return t;
}

inline sim::controller_ptr make(const nlohmann::json& spec) {
  return sim::controller_registry().create(spec, "controller");
}

inline sim::observation ball_at(double angle_deg, double distance_m) {
  sim::observation o;
  o.ball_angle_deg = angle_deg;
  o.ball_distance_m = distance_m;
  o.wall_angle_deg = 180.0;
  o.wall_distance_m = 0.5;
  o.wall_clearance_m = 0.45;
  return o;
}

inline std::string source(const std::string& rel) {
  return std::string(GNP_SOURCE_DIR) + "/" + rel;
}

}  // namespace gnp::control::test

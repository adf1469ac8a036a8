#pragma once
// A small GNP space and genome, and recordings of them, shared by the replay tests.

#include <string>

#include <nlohmann/json.hpp>

#include "evo/gnp_program.hpp"
#include "evo/gnp_space.hpp"
#include "evo/graph_export.hpp"
#include "replay/trace_recording.hpp"
#include "sim/scenario.hpp"
#include "tests/evo/test_util.hpp"

namespace gnp::replay::test {

inline const char* k_library = R"({"library": [
    {"id": "ball-angle", "count": 1}, {"id": "forward-fast", "count": 1},
    {"id": "turn-left-large", "count": 1}, {"id": "turn-right-large", "count": 1},
    {"id": "stop", "count": 1}, {"id": "ball-distance", "count": 1}]})";

/// Steers towards the ball: right -> turn right, ahead -> forward, left -> turn left; node 5
/// (stop) is never reached.
inline evo::gnp_genome steering() {
  using namespace evo::test;
  evo::gnp_genome g;
  g.nodes = {start(1),
             node(evo::node_type::judgment, 1, {sub("ball-angle", {4, 4, 2, 3, 3})}),
             node(evo::node_type::processing, 5, {sub("forward-fast", {1}, 0.0, 0.5)}),
             node(evo::node_type::processing, 5, {sub("turn-left-large", {1}, 0.0, 0.5)}),
             node(evo::node_type::processing, 5, {sub("turn-right-large", {1}, 0.0, 0.5)}),
             node(evo::node_type::processing, 5, {sub("stop", {1}, 0.0, 0.5)})};
  return g;
}

/// Holds what a recording points to.
struct recorded {
  sim::scenario_ptr scenario;
  sim::controller_ptr controller;
  sim::trace_document trace;
  std::string text;
};

/// `steps` steps of `episodes` episodes of `controller` (with `graph` when given) on `scenario`.
inline recorded record(sim::controller_ptr controller, const nlohmann::json& spec,
                       const nlohmann::json& graph, const std::string& scenario,
                       std::uint64_t steps, std::uint64_t episodes = 1) {
  recorded out;
  out.controller = std::move(controller);
  recording r;
  r.episode.steps = steps;
  out.scenario = sim::scenario_registry().create(scenario, "scenario", r.world);
  r.scenario = out.scenario.get();
  r.controller = out.controller.get();
  r.scenario_spec = scenario;
  r.controller_spec = spec;
  r.graph = graph;
  r.episodes = episodes;
  out.trace = record_trace(r, &out.text);
  return out;
}

/// A recording of the steering program, with its graph.
inline recorded record_steering(std::uint64_t steps, std::uint64_t episodes = 1) {
  static const evo::gnp_space space(nlohmann::json::parse(k_library));
  const evo::gnp_genome g = steering();
  return record(std::make_unique<evo::gnp_program>(space, g), "steering", evo::structure_json(g),
                "centre", steps, episodes);
}

}  // namespace gnp::replay::test

#pragma once
// Recording a trace to replay: runs episodes of a controller one after another with a JSON trace
// (sim/trace.hpp) and gives the trace back, read and validated (sim/trace_reader.hpp). For
// `gnp replay --controller|--run|--model` and for reports that link a replay of their episodes:
//
//   gnp::replay::recording r;
//   r.world = world; r.episode = options; r.scenario = scenario.get(); r.controller = &ctrl;
//   r.scenario_spec = "close-to-wall-1"; r.controller_spec = spec;
//   gnp::replay::write_replay_html(gnp::replay::record_trace(r), "replay.html");
//
// Every episode runs on its own clone of the controller, like sim::run_episodes, and ends with
// its metrics in the trace. A controller's `describe_last_action` fills the records' "action".
// When `graph` is given (evo::structure_json of the genome) and the controller is an
// evo::gnp_program, it is driven through `act_observed`, which records the nodes each step
// executes.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "sim/trace_reader.hpp"
#include "sim/world.hpp"

namespace gnp::replay {

struct recording {
  sim::world_def world;
  sim::episode_options episode;
  const sim::scenario* scenario = nullptr;      ///< required
  const sim::controller* controller = nullptr;  ///< required; cloned per episode
  nlohmann::json scenario_spec;                 ///< written to the trace as its scenario
  nlohmann::json controller_spec;               ///< written as controller.spec
  nlohmann::json graph;                         ///< null, or the GNP graph (controller.graph)
  std::uint64_t seed = 1;
  std::uint64_t first_episode = 0;
  std::uint64_t episodes = 1;
};

/// Runs the episodes and returns their trace; when `text` is given it receives the trace file's
/// text. Throws `gnp::input_error` for an invalid world (naming `world`).
sim::trace_document record_trace(const recording& r, std::string* text = nullptr);

}  // namespace gnp::replay

#pragma once
// Reading a JSON trace (the document trace_writer writes, sim/trace.hpp) back, validated: for
// `gnp replay` and anything else that looks at a recorded episode.
//
//   const gnp::sim::trace_document t = gnp::sim::read_trace_file("trace.json");
//   for (const auto& e : t.episodes) for (const auto& s : e.steps) use(s.obs.robot_x_m);
//
// Versions 1 and 2 are read. Everything is checked: the format name and version, every record's
// fields and their types (unknown keys refused), the grouping of records into episodes (each
// starts at step 0 and counts up by one; an episode does not come back after another began),
// the world and episode options (as in configs), and the per-episode metrics (each naming an
// episode of the records). A bad trace throws `gnp::input_error` naming the field, e.g.
// `records[12].robot.x_m: must be a number, got "a"`; read_trace_file puts the file in front.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/command.hpp"
#include "sim/episode.hpp"
#include "sim/observation.hpp"
#include "sim/world.hpp"

namespace gnp::sim {

/// One record: the observation after a step (or at the start), and what led to it.
struct trace_step {
  observation obs;             ///< sensors, ground truth, step, time and events (goal: 1 when set)
  std::optional<command> cmd;  ///< the command of the step; none for the step-0 record
  wheel_speeds target;         ///< the wheel speeds the command asked for
  std::vector<std::uint32_t> nodes;  ///< GNP: the nodes the step executed, in order
  std::string action;                ///< the controller's description of its choice
};

struct trace_episode {
  std::uint64_t index = 0;
  std::vector<trace_step> steps;  ///< steps[i].obs.step == i
  nlohmann::json metrics;         ///< to_json(episode_metrics), or null when not recorded
};

struct trace_document {
  int version = 0;
  world_def world;          ///< the FIRA default when the trace has none
  episode_options episode;  ///< the defaults when the trace has none
  nlohmann::json scenario;  ///< as recorded, or null
  nlohmann::json controller;
  nlohmann::json seed;
  std::vector<trace_episode> episodes;  ///< in the order of the records; at least one
};

/// Validates and converts a parsed trace; errors name the field from the document's root.
trace_document parse_trace(const nlohmann::json& doc);

/// Reads and validates a trace file; errors read `FILE: field: what`.
trace_document read_trace_file(const std::string& file);

/// The flags of an event list as trace_writer writes it (`ball_reached;wall_contact`); throws
/// `gnp::input_error` at `path` for an unknown name.
step_events parse_event_names(const std::string& names, const std::string& path);

}  // namespace gnp::sim

#pragma once
// Optional per-step traces: poses, the command, the wheel speeds it became, the sensors and the
// events of every step, as CSV (one row per step, a header line first) or as one JSON document.
// Records are written as the episode runs; a trace is for looking at, the metrics never read it.
//
// The JSON document (format version 2; sim/trace_reader.hpp reads and validates it):
//
//   {"format": "gnp-sim-trace", "version": 2,
//    "world": {...}, "episode": {...}, "scenario": ..., "controller": ..., "seed": ...,
//    "records": [{"episode", "step", "time_s", "robot": {...}, "ball": {...},
//                 "sensors": {...}, "events": "ball_reached;wall_contact",
//                 "command": {...}, "target": {...},      (not in an episode's step-0 record)
//                 "nodes": [3, 7],                        (GNP: the nodes the step executed)
//                 "action": "..."}, ...],                 (the controller's describe_last_action)
//    "episodes": [episode metrics (sim::to_json), ...]}
//
// The header members (world .. seed) are written when the trace_header gives them, "nodes" when
// `add_node` was called during the step, "action" when the controller given to
// `describe_actions_of` has something to say, and "episodes" when `end_episode` was called.
// Version 1 had only format, version and records.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/command.hpp"
#include "sim/controller.hpp"
#include "sim/metrics.hpp"
#include "sim/observation.hpp"

namespace gnp::sim {

enum class trace_format { csv, json };

/// The version of the JSON trace format written by trace_writer.
inline constexpr int trace_format_version = 2;

/// What a JSON trace says about its episodes before the records; null members are left out.
/// CSV traces ignore it.
struct trace_header {
  nlohmann::json world;       ///< to_json(world_def)
  nlohmann::json episode;     ///< to_json(episode_options)
  nlohmann::json scenario;    ///< the scenario's plug-in reference
  nlohmann::json controller;  ///< {"spec": ..., "graph": evo::structure_json(...)} or similar
  nlohmann::json seed;        ///< the run seed
};

class trace_writer {
 public:
  /// Writes to `out`, which must outlive the writer.
  trace_writer(std::ostream& out, trace_format format, const trace_header& header = {});
  ~trace_writer();
  trace_writer(const trace_writer&) = delete;
  trace_writer& operator=(const trace_writer&) = delete;

  /// The format a file name asks for: `.csv` or `.json`; throws `gnp::input_error` at `path`
  /// otherwise.
  static trace_format format_for(const std::string& file, const std::string& path = "--trace");

  /// The state an episode starts from (step 0, no command).
  void start(std::uint64_t episode, const observation& first);
  /// One step: the command given at the observation before, the wheel speeds it asked for, and
  /// the observation after (its events included).
  void record(std::uint64_t episode, const command& cmd, const wheel_speeds& target,
              const observation& after);
  /// Closes the JSON document (also done by the destructor). Nothing may be recorded after.
  void finish();

  /// JSON: every following record carries `c->describe_last_action()` as "action" when it is not
  /// empty (null: none). `c` must outlive its use; set it again for each episode's controller.
  void describe_actions_of(const controller* c) noexcept { m_described = c; }
  /// JSON: a node executed during the step being taken, in order (a GNP program's node
  /// observer calls it); the next record carries them as "nodes".
  void add_node(std::uint32_t node) { m_nodes.push_back(node); }
  /// JSON: the metrics of a finished episode, written as one entry of "episodes" by finish().
  void end_episode(const episode_metrics& m);

 private:
  void write(std::uint64_t episode, const command* cmd, const wheel_speeds* target,
             const observation& obs);

  std::ostream& m_out;
  trace_format m_format;
  bool m_first = true;
  bool m_finished = false;
  const controller* m_described = nullptr;
  std::vector<std::uint32_t> m_nodes;
  nlohmann::json m_episodes = nlohmann::json::array();
};

/// The names of the events set in `e`, joined by ';' (empty when none).
std::string event_names(const step_events& e);

}  // namespace gnp::sim

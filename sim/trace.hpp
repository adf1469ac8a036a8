#pragma once
// Optional per-step traces: poses, the command, the wheel speeds it became, the sensors and the
// events of every step, as CSV (one row per step, a header line first) or as one JSON document
// {"format": "gnp-sim-trace", "version": 1, "records": [{...}, ...]}. Records are written as the
// episode runs; a trace is for looking at, the metrics never read it.

#include <cstdint>
#include <ostream>
#include <string>

#include "sim/command.hpp"
#include "sim/observation.hpp"

namespace gnp::sim {

enum class trace_format { csv, json };

class trace_writer {
 public:
  /// Writes to `out`, which must outlive the writer.
  trace_writer(std::ostream& out, trace_format format);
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

 private:
  void write(std::uint64_t episode, const command* cmd, const wheel_speeds* target,
             const observation& obs);

  std::ostream& m_out;
  trace_format m_format;
  bool m_first = true;
  bool m_finished = false;
};

/// The names of the events set in `e`, joined by ';' (empty when none).
std::string event_names(const step_events& e);

}  // namespace gnp::sim

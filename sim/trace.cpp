#include "sim/trace.hpp"

#include <cstdio>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::sim {

namespace {

constexpr const char* csv_header =
    "episode,step,time_s,robot_x_m,robot_y_m,heading_deg,left_wheel_mps,right_wheel_mps,"
    "cmd_mode,cmd_left_mps,cmd_right_mps,cmd_speed_mps,cmd_steer_deg,target_left_mps,"
    "target_right_mps,ball_x_m,ball_y_m,ball_vx_mps,ball_vy_mps,ball_angle_deg,ball_distance_m,"
    "wall_angle_deg,wall_distance_m,wall_clearance_m,nearest_wall,events\n";

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string event_names(const step_events& e) {
  std::string out;
  auto add = [&out](bool on, const char* name) {
    if (!on) return;
    if (!out.empty()) out += ';';
    out += name;
  };
  add(e.ball_reached, "ball_reached");
  add(e.ball_respawned, "ball_respawned");
  add(e.wall_contact, "wall_contact");
  add(e.ball_contact, "ball_contact");
  add(e.ball_wall_bounce, "ball_wall_bounce");
  add(e.goal != 0, "goal");
  add(e.episode_end, "episode_end");
  return out;
}

trace_writer::trace_writer(std::ostream& out, trace_format format, const trace_header& header)
    : m_out(out), m_format(format) {
  if (m_format == trace_format::csv) {
    m_out << csv_header;
    return;
  }
  m_out << "{\"format\":\"gnp-sim-trace\",\"version\":" << trace_format_version;
  const std::pair<const char*, const nlohmann::json*> members[] = {
      {"world", &header.world},
      {"episode", &header.episode},
      {"scenario", &header.scenario},
      {"controller", &header.controller},
      {"seed", &header.seed}};
  for (const auto& [key, value] : members)
    if (!value->is_null()) m_out << ",\n\"" << key << "\":" << value->dump();
  m_out << ",\n\"records\":[";
}

trace_writer::~trace_writer() {
  finish();
}

trace_format trace_writer::format_for(const std::string& file, const std::string& path) {
  if (ends_with(file, ".csv")) return trace_format::csv;
  if (ends_with(file, ".json")) return trace_format::json;
  throw input_error(path, "trace file must end in .csv or .json, got \"" + file + "\"");
}

void trace_writer::start(std::uint64_t episode, const observation& first) {
  // Nodes run before an episode starts (none, normally) belong to no step.
  m_nodes.clear();
  write(episode, nullptr, nullptr, first);
}

void trace_writer::record(std::uint64_t episode, const command& cmd, const wheel_speeds& target,
                          const observation& after) {
  write(episode, &cmd, &target, after);
}

void trace_writer::end_episode(const episode_metrics& m) {
  if (m_format == trace_format::json) m_episodes.push_back(to_json(m));
}

void trace_writer::finish() {
  if (m_finished) return;
  m_finished = true;
  if (m_format == trace_format::json) {
    m_out << "\n]";
    if (!m_episodes.empty()) m_out << ",\n\"episodes\":" << m_episodes.dump();
    m_out << "}\n";
  }
  m_out.flush();
}

void trace_writer::write(std::uint64_t episode, const command* cmd, const wheel_speeds* target,
                         const observation& o) {
  const bool steer = cmd != nullptr && cmd->mode == command_mode::steer;
  if (m_format == trace_format::csv) {
    char buf[1024];
    const command c = cmd ? *cmd : command{};
    const wheel_speeds t = target ? *target : wheel_speeds{};
    std::snprintf(buf, sizeof buf,
                  "%llu,%llu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
                  "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,",
                  static_cast<unsigned long long>(episode), static_cast<unsigned long long>(o.step),
                  o.time_s, o.robot_x_m, o.robot_y_m, o.heading_deg, o.left_wheel_mps,
                  o.right_wheel_mps, cmd == nullptr ? "" : (steer ? "steer" : "wheels"), c.left_mps,
                  c.right_mps, c.speed_mps, c.steer_deg, t.left_mps, t.right_mps, o.ball_x_m,
                  o.ball_y_m, o.ball_vx_mps, o.ball_vy_mps, o.ball_angle_deg, o.ball_distance_m,
                  o.wall_angle_deg, o.wall_distance_m, o.wall_clearance_m, o.nearest_wall);
    m_out << buf << event_names(o.events) << '\n';
    m_nodes.clear();
    return;
  }
  nlohmann::json r = {{"episode", episode},
                      {"step", o.step},
                      {"time_s", o.time_s},
                      {"robot",
                       {{"x_m", o.robot_x_m},
                        {"y_m", o.robot_y_m},
                        {"heading_deg", o.heading_deg},
                        {"left_wheel_mps", o.left_wheel_mps},
                        {"right_wheel_mps", o.right_wheel_mps}}},
                      {"ball",
                       {{"x_m", o.ball_x_m},
                        {"y_m", o.ball_y_m},
                        {"vx_mps", o.ball_vx_mps},
                        {"vy_mps", o.ball_vy_mps}}},
                      {"sensors",
                       {{"ball_angle_deg", o.ball_angle_deg},
                        {"ball_distance_m", o.ball_distance_m},
                        {"wall_angle_deg", o.wall_angle_deg},
                        {"wall_distance_m", o.wall_distance_m},
                        {"wall_clearance_m", o.wall_clearance_m},
                        {"nearest_wall", o.nearest_wall},
                        {"speed_mps", o.speed_mps}}},
                      {"events", event_names(o.events)}};
  if (cmd != nullptr) {
    r["command"] =
        steer ? nlohmann::json{{"mode", "steer"},
                               {"speed_mps", cmd->speed_mps},
                               {"steer_deg", cmd->steer_deg}}
              : nlohmann::json{
                    {"mode", "wheels"}, {"left_mps", cmd->left_mps}, {"right_mps", cmd->right_mps}};
    r["target"] = {{"left_mps", target->left_mps}, {"right_mps", target->right_mps}};
  }
  if (!m_nodes.empty()) {
    r["nodes"] = m_nodes;
    m_nodes.clear();
  }
  if (cmd != nullptr && m_described != nullptr) {
    std::string action = m_described->describe_last_action();
    if (!action.empty()) r["action"] = std::move(action);
  }
  m_out << (m_first ? "\n" : ",\n") << r.dump();
  m_first = false;
}

}  // namespace gnp::sim

#include "sim/trace_reader.hpp"

#include <algorithm>
#include <cstring>
#include <set>

#include "core/error.hpp"
#include "core/json_io.hpp"

namespace gnp::sim {
namespace {

using nlohmann::json;

std::string shown(const json& j) {
  std::string s = j.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

/// The members of one JSON object, read by name; `done` refuses the keys nobody asked for.
class object_reader {
 public:
  object_reader(const json& j, std::string path) : m_j(j), m_path(std::move(path)) {
    if (!j.is_object()) throw input_error(m_path, "must be an object, got " + shown(j));
  }

  const json* find(const char* key) {
    m_known.push_back(key);
    const auto it = m_j.find(key);
    return it == m_j.end() ? nullptr : &*it;
  }
  const json& at(const char* key) {
    const json* v = find(key);
    if (v == nullptr) throw input_error(m_path, std::string("missing \"") + key + "\"");
    return *v;
  }
  double number(const char* key) {
    const json& v = at(key);
    if (!v.is_number()) throw input_error(path(key), "must be a number, got " + shown(v));
    return v.get<double>();
  }
  std::uint64_t count(const char* key) { return count_of(at(key), path(key)); }
  static std::uint64_t count_of(const json& v, const std::string& where) {
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
      throw input_error(where, "must be an integer >= 0, got " + shown(v));
    return v.get<std::uint64_t>();
  }
  std::string text(const char* key) {
    const json& v = at(key);
    if (!v.is_string()) throw input_error(path(key), "must be a string, got " + shown(v));
    return v.get<std::string>();
  }
  std::string path(const char* key) const { return join_path(m_path, key); }

  void done() const {
    for (const auto& item : m_j.items())
      if (std::find(m_known.begin(), m_known.end(), item.key()) == m_known.end())
        throw input_error(join_path(m_path, item.key()), "unknown key");
  }

 private:
  const json& m_j;
  std::string m_path;
  std::vector<std::string> m_known;
};

command read_command(const json& j, const std::string& path) {
  object_reader r(j, path);
  const std::string mode = r.text("mode");
  command c;
  if (mode == "steer") {
    c = command::steer(r.number("speed_mps"), r.number("steer_deg"));
  } else if (mode == "wheels") {
    c = command::wheels(r.number("left_mps"), r.number("right_mps"));
  } else {
    throw input_error(r.path("mode"), "must be \"steer\" or \"wheels\", got \"" + mode + "\"");
  }
  r.done();
  return c;
}

trace_step read_step(const json& j, const std::string& path, std::uint64_t& episode, int version) {
  object_reader r(j, path);
  trace_step s;
  episode = r.count("episode");
  observation& o = s.obs;
  o.step = r.count("step");
  o.time_s = r.number("time_s");
  {
    object_reader robot(r.at("robot"), r.path("robot"));
    o.robot_x_m = robot.number("x_m");
    o.robot_y_m = robot.number("y_m");
    o.heading_deg = robot.number("heading_deg");
    o.left_wheel_mps = robot.number("left_wheel_mps");
    o.right_wheel_mps = robot.number("right_wheel_mps");
    robot.done();
  }
  {
    object_reader ball(r.at("ball"), r.path("ball"));
    o.ball_x_m = ball.number("x_m");
    o.ball_y_m = ball.number("y_m");
    o.ball_vx_mps = ball.number("vx_mps");
    o.ball_vy_mps = ball.number("vy_mps");
    ball.done();
  }
  {
    object_reader sensors(r.at("sensors"), r.path("sensors"));
    o.ball_angle_deg = sensors.number("ball_angle_deg");
    o.ball_distance_m = sensors.number("ball_distance_m");
    o.wall_angle_deg = sensors.number("wall_angle_deg");
    o.wall_distance_m = sensors.number("wall_distance_m");
    o.wall_clearance_m = sensors.number("wall_clearance_m");
    const std::uint64_t wall = sensors.count("nearest_wall");
    if (wall < 1 || wall > 8)
      throw input_error(sensors.path("nearest_wall"),
                        "must be a wall 1..8, got " + std::to_string(wall));
    o.nearest_wall = static_cast<int>(wall);
    o.speed_mps = sensors.number("speed_mps");
    sensors.done();
  }
  o.events = parse_event_names(r.text("events"), r.path("events"));
  const json* cmd = r.find("command");
  const json* target = r.find("target");
  if ((cmd == nullptr) != (o.step == 0))
    throw input_error(o.step == 0 ? r.path("command") : path,
                      o.step == 0 ? "the step-0 record of an episode has no command"
                                  : "missing \"command\" (every step after 0 has one)");
  if ((target == nullptr) != (cmd == nullptr))
    throw input_error(cmd == nullptr ? r.path("target") : path,
                      cmd == nullptr ? "a target without a command" : "missing \"target\"");
  if (cmd != nullptr) {
    s.cmd = read_command(*cmd, r.path("command"));
    object_reader t(*target, r.path("target"));
    s.target.left_mps = t.number("left_mps");
    s.target.right_mps = t.number("right_mps");
    t.done();
  }
  if (version >= 2) {
    if (const json* nodes = r.find("nodes")) {
      const std::string where = r.path("nodes");
      if (!nodes->is_array()) throw input_error(where, "must be an array of node indices");
      for (std::size_t k = 0; k < nodes->size(); ++k) {
        const std::uint64_t n = object_reader::count_of((*nodes)[k], join_path(where, k));
        if (n > 0xffffffffu) throw input_error(join_path(where, k), "node index out of range");
        s.nodes.push_back(static_cast<std::uint32_t>(n));
      }
    }
    if (r.find("action") != nullptr) s.action = r.text("action");
  }
  r.done();
  return s;
}

void check_metrics(const json& m, const std::string& path) {
  object_reader r(m, path);
  // The counters a replay shows must be counts; the rest is kept as written.
  for (const char* key : {"episode", "steps", "balls_reached", "wall_contacts",
                          "wall_contact_steps", "close_to_wall_steps", "ball_contacts"})
    if (r.find(key) != nullptr) r.count(key);
  r.count("episode");
}

}  // namespace

step_events parse_event_names(const std::string& names, const std::string& path) {
  step_events e;
  if (names.empty()) return e;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t sep = names.find(';', begin);
    const std::size_t end = sep == std::string::npos ? names.size() : sep;
    const std::string name = names.substr(begin, end - begin);
    if (name == "ball_reached")
      e.ball_reached = true;
    else if (name == "ball_respawned")
      e.ball_respawned = true;
    else if (name == "wall_contact")
      e.wall_contact = true;
    else if (name == "ball_contact")
      e.ball_contact = true;
    else if (name == "ball_wall_bounce")
      e.ball_wall_bounce = true;
    else if (name == "goal")
      e.goal = 1;
    else if (name == "episode_end")
      e.episode_end = true;
    else
      throw input_error(path, "unknown event \"" + name + "\" in \"" + names + "\"");
    if (sep == std::string::npos) return e;
    begin = sep + 1;
  }
}

trace_document parse_trace(const json& doc) {
  object_reader r(doc, "");
  trace_document t;
  const json& format = r.at("format");
  if (format != "gnp-sim-trace")
    throw input_error("format", "must be \"gnp-sim-trace\", got " + shown(format));
  const json& version = r.at("version");
  if (!version.is_number_integer() || version.get<long long>() < 1 ||
      version.get<long long>() > trace_format_version)
    throw input_error("version", "must be 1 to " + std::to_string(trace_format_version) + ", got " +
                                     shown(version));
  t.version = version.get<int>();
  if (t.version >= 2) {
    if (const json* w = r.find("world")) t.world = world_def_from_json(*w, "world");
    if (const json* e = r.find("episode")) t.episode = episode_options_from_json(*e, "episode");
    if (const json* s = r.find("scenario")) t.scenario = *s;
    if (const json* c = r.find("controller")) t.controller = *c;
    if (const json* s = r.find("seed")) t.seed = *s;
  }
  const json& records = r.at("records");
  if (!records.is_array()) throw input_error("records", "must be an array of records");
  if (records.empty()) throw input_error("records", "has no record");
  std::set<std::uint64_t> seen;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const std::string path = join_path("records", i);
    std::uint64_t episode = 0;
    trace_step s = read_step(records[i], path, episode, t.version);
    const bool starts = t.episodes.empty() || t.episodes.back().index != episode;
    if (starts) {
      if (!seen.insert(episode).second)
        throw input_error(join_path(path, "episode"),
                          "episode " + std::to_string(episode) + " comes back after another one");
      if (s.obs.step != 0)
        throw input_error(join_path(path, "step"),
                          "an episode starts at step 0, got " + std::to_string(s.obs.step));
      t.episodes.push_back({episode, {}, nullptr});
    } else if (s.obs.step != t.episodes.back().steps.size()) {
      throw input_error(join_path(path, "step"),
                        "expected step " + std::to_string(t.episodes.back().steps.size()) +
                            ", got " + std::to_string(s.obs.step));
    }
    t.episodes.back().steps.push_back(std::move(s));
  }
  if (t.version >= 2) {
    if (const json* metrics = r.find("episodes")) {
      if (!metrics->is_array())
        throw input_error("episodes", "must be an array of episode metrics");
      for (std::size_t i = 0; i < metrics->size(); ++i) {
        const std::string path = join_path("episodes", i);
        const json& m = (*metrics)[i];
        check_metrics(m, path);
        const std::uint64_t index = m.at("episode").get<std::uint64_t>();
        const auto e = std::find_if(t.episodes.begin(), t.episodes.end(),
                                    [&](const trace_episode& x) { return x.index == index; });
        if (e == t.episodes.end())
          throw input_error(join_path(path, "episode"),
                            "no records of episode " + std::to_string(index));
        if (!e->metrics.is_null())
          throw input_error(join_path(path, "episode"),
                            "episode " + std::to_string(index) + " has metrics twice");
        e->metrics = m;
      }
    }
  }
  r.done();
  return t;
}

trace_document read_trace_file(const std::string& file) {
  const json doc = read_json_file(file);
  try {
    return parse_trace(doc);
  } catch (const input_error& e) {
    throw input_error(file, e.what());
  }
}

}  // namespace gnp::sim

#include "evo/nodes/soccer_nodes.hpp"

#include <cmath>

#include "control/reward.hpp"
#include "core/error.hpp"
#include "sim/geometry.hpp"

namespace gnp::evo {

double sensor_judgment::measure(const sim::observation& obs) const noexcept {
  switch (m_sensor) {
    case sensor::ball_angle:
      return obs.ball_angle_deg;
    case sensor::ball_distance:
      return obs.ball_distance_m;
    case sensor::wall_distance:
      return obs.wall_distance_m;
    case sensor::wall_angle:
      return obs.wall_angle_deg;
    case sensor::ball_wall_gap: {
      // The ball's offset along the outward normal of the robot's nearest wall, from the robot's
      // own sensors: a robot can tell a ball lying at that wall without knowing the field.
      const double along = obs.ball_distance_m *
                           std::cos((obs.ball_angle_deg - obs.wall_angle_deg) * sim::rad_per_deg);
      const double gap = obs.wall_distance_m - along;
      return gap > 0.0 ? gap : 0.0;
    }
    case sensor::heading: {
      const double u = obs.heading_deg + 45.0;
      return u < 0.0 ? u + 360.0 : (u >= 360.0 ? u - 360.0 : u);
    }
  }
  return 0.0;
}

void motion_node::process(const sim::observation&, double param, sim::command& cmd) {
  const double scale = 0.75 + 0.5 * param;
  switch (m_kind) {
    case kind::forward:
      cmd = sim::command::steer(m_value * scale, 0.0);
      return;
    case kind::turn: {
      const double speed = cmd.mode == sim::command_mode::steer
                               ? cmd.speed_mps
                               : 0.5 * (cmd.left_mps + cmd.right_mps);
      cmd = sim::command::steer(speed, m_value * scale);
      return;
    }
    case kind::stop:
      cmd = sim::command::stop();
      return;
  }
}

controller_node::controller_node(sim::controller_ptr c, nlohmann::json reward)
    : m_controller(std::move(c)), m_reward_spec(std::move(reward)) {
  // Rewards keep no state between steps, but each copy of the node gets its own instance so
  // that copies on different threads share nothing.
  if (!m_reward_spec.is_null())
    m_reward = control::reward_registry().create(m_reward_spec, "reward");
}

void controller_node::process(const sim::observation& obs, double, sim::command& cmd) {
  cmd = m_controller->act(obs);
  if (m_learns) {
    m_before = obs;
    m_cmd = cmd;
    m_acted = true;
  }
}

void controller_node::reset(const sim::episode_context& ctx) {
  m_controller->reset(ctx);
  m_learns = m_controller->learns();
  m_acted = false;
}

void controller_node::learn(const sim::observation& next, double reward) {
  // A step another node drove is not this controller's to learn from.
  if (!m_acted) return;
  m_acted = false;
  m_controller->learn(next, m_reward ? m_reward->reward(m_before, m_cmd, next) : reward);
}

namespace {

std::vector<double> thresholds_from(const nlohmann::json& p) {
  const auto& t = p.at("thresholds");
  std::vector<double> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!t[i].is_number())
      throw input_error(join_path("thresholds", i), "must be a number, got " + t[i].dump());
    out.push_back(t[i].get<double>());
    if (i > 0 && !(out[i] > out[i - 1]))
      throw input_error(join_path("thresholds", i), "thresholds must be strictly ascending");
  }
  if (out.empty()) throw input_error("thresholds", "needs at least one threshold");
  return out;
}

void add_judgment(const char* id, const char* doc, sensor_judgment::sensor s,
                  std::vector<double> defaults) {
  node_function_registry().add({id, doc,
                                schema().add({"thresholds",
                                              param_type::array,
                                              nlohmann::json(defaults),
                                              {},
                                              {},
                                              {},
                                              "ascending thresholds; branches = thresholds + 1"}),
                                [s](const nlohmann::json& p) -> node_function_ptr {
                                  return std::make_unique<sensor_judgment>(s, thresholds_from(p));
                                }});
}

void add_motion(const char* id, const char* doc, motion_node::kind k, const char* key, double value,
                const char* key_doc) {
  schema sc;
  if (k != motion_node::kind::stop) sc.number(key, value, std::nullopt, std::nullopt, key_doc);
  node_function_registry().add(
      {id, doc, sc, [k, key](const nlohmann::json& p) -> node_function_ptr {
         return std::make_unique<motion_node>(
             k, k == motion_node::kind::stop ? 0.0 : p.at(key).get<double>());
       }});
}

[[maybe_unused]] const bool soccer_nodes_registered = [] {
  using S = sensor_judgment::sensor;
  add_judgment("ball-angle", "angle to the ball, deg (5 branches: far right .. far left)",
               S::ball_angle, {-60.0, -15.0, 15.0, 60.0});
  add_judgment("ball-distance", "distance to the ball, m (near, middle, far)", S::ball_distance,
               {0.15, 0.45});
  add_judgment("wall-distance", "distance to the nearest wall, m (near, middle, far)",
               S::wall_distance, {0.08, 0.20});
  add_judgment("wall-angle", "angle to the nearest wall, deg (5 branches)", S::wall_angle,
               {-90.0, -30.0, 30.0, 90.0});
  add_judgment("ball-wall-distance",
               "distance from the ball to the robot's nearest wall line, m (at the wall, near, "
               "open), from the ball and wall sensors",
               S::ball_wall_gap, {0.10, 0.30});
  add_judgment("heading",
               "absolute heading: east, north, west, south (measured as (heading + 45) mod 360)",
               S::heading, {90.0, 180.0, 270.0});
  using K = motion_node::kind;
  const char* speed_doc = "nominal forward speed, m/s (the param gene scales it by 0.75..1.25)";
  const char* turn_doc = "nominal heading change per step, deg, CCW + (scaled by 0.75..1.25)";
  add_motion("forward-slow", "straight ahead, slowly", K::forward, "speed_mps", 0.2, speed_doc);
  add_motion("forward-medium", "straight ahead, medium speed", K::forward, "speed_mps", 0.5,
             speed_doc);
  add_motion("forward-fast", "straight ahead, fast", K::forward, "speed_mps", 0.9, speed_doc);
  add_motion("turn-left-small", "turn left a little, keeping the speed", K::turn, "steer_deg", 4.0,
             turn_doc);
  add_motion("turn-left-large", "turn left a lot, keeping the speed", K::turn, "steer_deg", 12.0,
             turn_doc);
  add_motion("turn-right-small", "turn right a little, keeping the speed", K::turn, "steer_deg",
             -4.0, turn_doc);
  add_motion("turn-right-large", "turn right a lot, keeping the speed", K::turn, "steer_deg", -12.0,
             turn_doc);
  add_motion("stop", "stop both wheels", K::stop, "", 0.0, "");
  add_motion("reverse", "straight back", K::forward, "speed_mps", -0.3, speed_doc);
  node_function_registry().add(
      {"controller", "one step of a registered sim controller (pursue, flc-pursuit, ...)",
       schema()
           .any("controller", "pursue", "the controller: an id or {id, params}")
           .any("reward", nullptr,
                "what a learning controller (mode: learning) learns from: null, the episode's "
                "reward; a reward {id, params}; or \"training\", a trained controller's "
                "training reward"),
       [](const nlohmann::json& p) -> node_function_ptr {
         return std::make_unique<controller_node>(
             sim::controller_registry().create(p.at("controller"), "controller"), p.at("reward"));
       },
       [](nlohmann::json p, const std::string& path) {
         p["controller"] =
             sim::controller_registry().resolve(p.at("controller"), join_path(path, "controller"));
         const std::string reward_path = join_path(path, "reward");
         if (p.at("reward") == "training") {
           const auto& c = p.at("controller");
           if (c.at("id") != "trained")
             throw input_error(reward_path, "\"training\" needs a trained controller, got '" +
                                                c.at("id").get<std::string>() + "'");
           p["reward"] = c.at("params").at("train").at("reward");
         } else if (!p.at("reward").is_null()) {
           p["reward"] = control::reward_registry().resolve(p.at("reward"), reward_path);
         }
         return p;
       }});
  return true;
}();

}  // namespace
}  // namespace gnp::evo

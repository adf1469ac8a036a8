#pragma once
// The soccer node library: judgments on the robot's sensors and processing nodes that act.
//
// Judgments (branches; default thresholds, each overridable with the `thresholds` parameter):
//   ball-angle     angle to the ball, deg: 5 branches at -60, -15, 15, 60
//                  (far right, right, ahead, left, far left)
//   ball-distance  distance to the ball, m: 3 branches at 0.15, 0.45 (near, middle, far)
//   wall-distance  distance from the robot centre to the nearest wall, m: 3 at 0.08, 0.20
//   wall-angle     angle to the nearest wall, deg: 5 branches at -90, -30, 30, 90
//   ball-wall-distance  distance from the ball centre to the robot's nearest wall line, m:
//                  3 branches at 0.10, 0.30 (at the wall, near, open); computed from the ball
//                  and wall sensors, wall_distance - ball_distance cos(ball_angle - wall_angle),
//                  clamped at 0
//   heading        absolute heading: 4 branches, east (-45, 45], north, west, south; measured
//                  as (heading + 45) mod 360 with thresholds 90, 180, 270
// Processing (the param gene scales the nominal value by 0.75 + 0.5 param, i.e. +-25 %):
//   forward-slow / forward-medium / forward-fast   straight ahead at 0.2 / 0.5 / 0.9 m/s
//   turn-left-small / turn-left-large              heading change +4 / +12 deg per step, keeping
//   turn-right-small / turn-right-large            the current forward speed (-4 / -12 deg)
//   stop                                           both wheels stopped
//   reverse                                        straight back at 0.3 m/s
//   controller                                     one step of any registered sim controller,
//                                                  by id (`controller`: "pursue",
//                                                  "flc-pursuit", a trained Fuzzy-RL agent ...)

#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "evo/node_function.hpp"
#include "sim/episode.hpp"

namespace gnp::evo {

/// A judgment on one sensor value with fixed thresholds.
class sensor_judgment final : public node_function {
 public:
  enum class sensor {
    ball_angle,
    ball_distance,
    wall_distance,
    wall_angle,
    ball_wall_gap,
    heading
  };
  /// `thresholds` ascending and non-empty (checked by the registration).
  sensor_judgment(sensor s, std::vector<double> thresholds)
      : m_sensor(s), m_thresholds(std::move(thresholds)) {}

  node_type type() const noexcept override { return node_type::judgment; }
  double measure(const sim::observation& obs) const noexcept override;
  std::span<const double> thresholds() const noexcept override { return m_thresholds; }
  node_function_ptr clone() const override { return std::make_unique<sensor_judgment>(*this); }

 private:
  sensor m_sensor;
  std::vector<double> m_thresholds;
};

/// Sets (speed, steering) or changes the steering only.
class motion_node final : public node_function {
 public:
  enum class kind { forward, turn, stop };
  /// forward: `value` is the speed, m/s (negative reverses); turn: the heading change per step,
  /// deg (positive turns left); stop: unused.
  motion_node(kind k, double value) : m_kind(k), m_value(value) {}

  node_type type() const noexcept override { return node_type::processing; }
  void process(const sim::observation& obs, double param, sim::command& cmd) override;
  bool uses_param() const noexcept override { return m_kind != kind::stop; }
  node_function_ptr clone() const override { return std::make_unique<motion_node>(*this); }

 private:
  kind m_kind;
  double m_value;
};

/// Runs a whole controller for the step. A controller that learns (a trained one in `mode:
/// learning`) learns from the steps it drove, rewarded by `reward` (its training reward, say) when
/// one is given, else by the episode's reward.
class controller_node final : public node_function {
 public:
  /// `reward`: a resolved reward reference (control/reward.hpp), or null.
  controller_node(sim::controller_ptr c, nlohmann::json reward);

  node_type type() const noexcept override { return node_type::processing; }
  void process(const sim::observation& obs, double, sim::command& cmd) override;
  void reset(const sim::episode_context& ctx) override;
  void end_episode(const sim::observation& last) override { m_controller->end_episode(last); }
  bool learns() const override { return m_learns; }
  void learn(const sim::observation& next, double reward) override;
  node_function_ptr clone() const override {
    return std::make_unique<controller_node>(m_controller->clone(), m_reward_spec);
  }
  void bind_models(model_source& models) override { m_controller->bind_models(models); }
  const sim::controller& controller() const noexcept { return *m_controller; }

 private:
  sim::controller_ptr m_controller;
  nlohmann::json m_reward_spec;
  std::unique_ptr<sim::reward_function> m_reward;  ///< null: the episode's reward
  bool m_learns = false;
  // The step this node drove, for its reward.
  bool m_acted = false;
  sim::observation m_before;
  sim::command m_cmd;
};

}  // namespace gnp::evo

#pragma once
// Episode metrics, streamed: the accumulator sees each observation once, as the episode runs, and
// keeps sums and counters only (plus one number per finished window), so no trace is needed.
//
// Definitions (per episode; see docs/simulator.md):
// - balls_reached: reach events (see episode.hpp);
// - mean_time_to_reach_s: mean time from the episode start or the last respawn to a reach, over
//   the reaches (null without any);
// - mean_abs_ball_angle_deg: mean of |ball_angle_deg| over the observations after each step;
//   `windows`: the same per consecutive window of W steps, for learning curves (full windows only);
// - wall_contacts: contact onsets (a step with a robot-wall contact after one without);
//   wall_contact_steps: steps with a contact; close_to_wall_steps: steps ending with the robot's
//   body closer than `close_wall_m` (default 5 cm) to a wall;
// - distance_m: wheel odometry, the sum of |forward speed| * dt; mean_speed_mps: distance_m /
//   time_s; reversals: sign changes of the forward speed, ignoring speeds below
//   `reversal_speed_mps`;
// - ball_contacts: steps with a robot-ball contact; goals: goal events.

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/ball.hpp"
#include "sim/observation.hpp"
#include "sim/robot.hpp"

namespace gnp::sim {

struct metrics_options {
  std::vector<std::uint64_t> windows{50, 500};  ///< window lengths W in steps, each >= 1
  double close_wall_m = 0.05;
  double reversal_speed_mps = 0.01;
};

struct window_series {
  std::uint64_t window_steps = 0;
  std::vector<double> mean_abs_ball_angle_deg;  ///< one entry per full window
};

struct episode_metrics {
  std::uint64_t episode_index = 0;
  std::uint64_t steps = 0;
  double time_s = 0.0;
  std::uint64_t balls_reached = 0;
  double time_to_reach_sum_s = 0.0;
  double abs_ball_angle_sum_deg = 0.0;
  std::vector<window_series> windows;
  std::uint64_t wall_contacts = 0;
  std::uint64_t wall_contact_steps = 0;
  std::uint64_t close_to_wall_steps = 0;
  std::uint64_t ball_contacts = 0;
  std::uint64_t goals = 0;
  std::uint64_t reversals = 0;
  double distance_m = 0.0;
  robot_state final_robot;
  ball_state final_ball;

  /// NaN when no ball was reached.
  double mean_time_to_reach_s() const noexcept;
  double mean_abs_ball_angle_deg() const noexcept;
  double mean_speed_mps() const noexcept;
};

class metrics_accumulator {
 public:
  explicit metrics_accumulator(metrics_options options = {});

  /// Starts an episode of at most `max_steps` steps of `dt_s`.
  void begin(std::uint64_t episode_index, std::uint64_t max_steps, double dt_s);
  /// The observation after a step (its events included).
  void add(const observation& obs) noexcept {
    ++m_m.steps;
    ++m_since_spawn;
    const double a = obs.ball_angle_deg < 0.0 ? -obs.ball_angle_deg : obs.ball_angle_deg;
    m_m.abs_ball_angle_sum_deg += a;
    if (obs.events.ball_reached) {
      ++m_m.balls_reached;
      m_m.time_to_reach_sum_s += static_cast<double>(m_since_spawn) * m_dt_s;
      m_since_spawn = 0;
    }
    if (obs.events.wall_contact) {
      ++m_m.wall_contact_steps;
      if (!m_in_contact) ++m_m.wall_contacts;
    }
    m_in_contact = obs.events.wall_contact;
    if (obs.wall_clearance_m < m_options.close_wall_m) ++m_m.close_to_wall_steps;
    if (obs.events.ball_contact) ++m_m.ball_contacts;
    if (obs.events.goal != 0) ++m_m.goals;
    const double v = obs.speed_mps;
    m_m.distance_m += (v < 0.0 ? -v : v) * m_dt_s;
    if (v > m_options.reversal_speed_mps || v < -m_options.reversal_speed_mps) {
      const int sign = v > 0.0 ? 1 : -1;
      if (m_last_sign != 0 && sign != m_last_sign) ++m_m.reversals;
      m_last_sign = sign;
    }
    for (auto& w : m_windows) {
      w.sum += a;
      if (++w.count == w.length) {
        w.series->mean_abs_ball_angle_deg.push_back(w.sum / static_cast<double>(w.length));
        w.sum = 0.0;
        w.count = 0;
      }
    }
  }
  /// The episode's metrics, with the final state of robot and ball.
  episode_metrics finish(const robot_state& robot, const ball_state& ball);

  const metrics_options& options() const noexcept { return m_options; }

 private:
  struct window_acc {
    std::uint64_t length;
    std::uint64_t count;
    double sum;
    window_series* series;
  };
  metrics_options m_options;
  episode_metrics m_m;
  std::vector<window_acc> m_windows;
  double m_dt_s = 0.0;
  std::uint64_t m_since_spawn = 0;
  bool m_in_contact = false;
  int m_last_sign = 0;
};

/// One episode's metrics as JSON (means computed, null where undefined).
nlohmann::json to_json(const episode_metrics& m);

/// Metrics pooled over episodes: counts and distances averaged per episode, the mean time to
/// reach pooled over all reaches, mean angles weighted by steps, window series averaged entry by
/// entry over the episodes that have that entry. {"episodes": n, ...}.
nlohmann::json summarize(const std::vector<episode_metrics>& episodes);

}  // namespace gnp::sim

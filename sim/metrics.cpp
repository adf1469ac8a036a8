#include "sim/metrics.hpp"

#include <cmath>
#include <limits>

#include "sim/geometry.hpp"

namespace gnp::sim {

double episode_metrics::mean_time_to_reach_s() const noexcept {
  return balls_reached == 0 ? std::numeric_limits<double>::quiet_NaN()
                            : time_to_reach_sum_s / static_cast<double>(balls_reached);
}
double episode_metrics::mean_abs_ball_angle_deg() const noexcept {
  return steps == 0 ? 0.0 : abs_ball_angle_sum_deg / static_cast<double>(steps);
}
double episode_metrics::mean_speed_mps() const noexcept {
  return time_s > 0.0 ? distance_m / time_s : 0.0;
}

metrics_accumulator::metrics_accumulator(metrics_options options) : m_options(std::move(options)) {}

void metrics_accumulator::begin(std::uint64_t episode_index, std::uint64_t max_steps, double dt_s) {
  m_m = episode_metrics{};
  m_m.episode_index = episode_index;
  m_dt_s = dt_s;
  m_since_spawn = 0;
  m_in_contact = false;
  m_last_sign = 0;
  m_m.windows.resize(m_options.windows.size());
  m_windows.clear();
  for (std::size_t i = 0; i < m_options.windows.size(); ++i) {
    const std::uint64_t length = m_options.windows[i] == 0 ? 1 : m_options.windows[i];
    m_m.windows[i].window_steps = length;
    m_m.windows[i].mean_abs_ball_angle_deg.reserve(max_steps / length);
    m_windows.push_back({length, 0, 0.0, &m_m.windows[i]});
  }
}

episode_metrics metrics_accumulator::finish(const robot_state& robot, const ball_state& ball) {
  m_m.time_s = static_cast<double>(m_m.steps) * m_dt_s;
  m_m.final_robot = robot;
  m_m.final_ball = ball;
  m_windows.clear();
  return std::move(m_m);
}

namespace {
nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json to_json(const episode_metrics& m) {
  nlohmann::json windows = nlohmann::json::object();
  for (const auto& w : m.windows)
    windows[std::to_string(w.window_steps)] = w.mean_abs_ball_angle_deg;
  return {{"episode", m.episode_index},
          {"steps", m.steps},
          {"time_s", m.time_s},
          {"balls_reached", m.balls_reached},
          {"mean_time_to_reach_s", number_or_null(m.mean_time_to_reach_s())},
          {"mean_abs_ball_angle_deg", m.mean_abs_ball_angle_deg()},
          {"mean_abs_ball_angle_deg_per_window", windows},
          {"wall_contacts", m.wall_contacts},
          {"wall_contact_steps", m.wall_contact_steps},
          {"close_to_wall_steps", m.close_to_wall_steps},
          {"ball_contacts", m.ball_contacts},
          {"goals", m.goals},
          {"mean_speed_mps", m.mean_speed_mps()},
          {"reversals", m.reversals},
          {"distance_m", m.distance_m},
          {"final",
           {{"robot",
             {{"x_m", m.final_robot.x_m},
              {"y_m", m.final_robot.y_m},
              {"heading_deg", m.final_robot.heading_rad * deg_per_rad}}},
            {"ball",
             {{"x_m", m.final_ball.x_m},
              {"y_m", m.final_ball.y_m},
              {"vx_mps", m.final_ball.vx_mps},
              {"vy_mps", m.final_ball.vy_mps}}}}}};
}

nlohmann::json summarize(const std::vector<episode_metrics>& episodes) {
  const double n = static_cast<double>(episodes.size());
  double steps = 0, time = 0, reached = 0, reach_time = 0, angle_sum = 0, contacts = 0,
         contact_steps = 0, close = 0, ball_contacts = 0, goals = 0, reversals = 0, distance = 0;
  for (const auto& m : episodes) {
    steps += static_cast<double>(m.steps);
    time += m.time_s;
    reached += static_cast<double>(m.balls_reached);
    reach_time += m.time_to_reach_sum_s;
    angle_sum += m.abs_ball_angle_sum_deg;
    contacts += static_cast<double>(m.wall_contacts);
    contact_steps += static_cast<double>(m.wall_contact_steps);
    close += static_cast<double>(m.close_to_wall_steps);
    ball_contacts += static_cast<double>(m.ball_contacts);
    goals += static_cast<double>(m.goals);
    reversals += static_cast<double>(m.reversals);
    distance += m.distance_m;
  }
  nlohmann::json windows = nlohmann::json::object();
  if (!episodes.empty()) {
    for (std::size_t w = 0; w < episodes.front().windows.size(); ++w) {
      std::vector<double> sum;
      std::vector<double> count;
      for (const auto& m : episodes) {
        const auto& series = m.windows[w].mean_abs_ball_angle_deg;
        if (series.size() > sum.size()) {
          sum.resize(series.size(), 0.0);
          count.resize(series.size(), 0.0);
        }
        for (std::size_t i = 0; i < series.size(); ++i) {
          sum[i] += series[i];
          count[i] += 1.0;
        }
      }
      for (std::size_t i = 0; i < sum.size(); ++i)
        sum[i] /= count[i];
      windows[std::to_string(episodes.front().windows[w].window_steps)] = sum;
    }
  }
  const auto per = [n](double x) { return n > 0 ? x / n : 0.0; };
  return {{"episodes", episodes.size()},
          {"steps", per(steps)},
          {"time_s", per(time)},
          {"balls_reached", per(reached)},
          {"mean_time_to_reach_s", reached > 0 ? nlohmann::json(reach_time / reached) : nullptr},
          {"mean_abs_ball_angle_deg", steps > 0 ? angle_sum / steps : 0.0},
          {"mean_abs_ball_angle_deg_per_window", windows},
          {"wall_contacts", per(contacts)},
          {"wall_contact_steps", per(contact_steps)},
          {"close_to_wall_steps", per(close)},
          {"ball_contacts", per(ball_contacts)},
          {"goals", per(goals)},
          {"mean_speed_mps", time > 0 ? distance / time : 0.0},
          {"reversals", per(reversals)},
          {"distance_m", per(distance)}};
}

}  // namespace gnp::sim

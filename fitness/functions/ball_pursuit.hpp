#pragma once
// `ball-pursuit`: scores chasing the ball from what happens each step.
//
//   score = w_balls * balls_reached
//         + w_angle * (1 - mean |ball angle| / 180)
//         + w_time  * max(0, 1 - mean time to reach / time_scale_s)   (0 without a reach)
// with the mean |ball angle| (deg) over the observations after each step and the time to reach
// (s) measured from the episode start or the last respawn. Objectives: balls_reached,
// mean_time_to_reach_s (NaN without a reach), mean_abs_ball_angle_deg.

#include "fitness/fitness_function.hpp"

namespace gnp::fitness {

struct ball_pursuit_weights {
  double balls = 1.0;
  double angle = 1.0;
  double time = 1.0;
  double time_scale_s = 10.0;
};

class ball_pursuit final : public fitness_function {
 public:
  explicit ball_pursuit(ball_pursuit_weights w) : m_w(w) {}

  std::vector<std::string> objective_names() const override {
    return {"balls_reached", "mean_time_to_reach_s", "mean_abs_ball_angle_deg"};
  }
  void begin() override;
  void observe(const sim::observation& before, const sim::command& cmd,
               const sim::observation& after) noexcept override;
  episode_score finish() override;
  fitness_function_ptr clone() const override { return std::make_unique<ball_pursuit>(*this); }

 private:
  ball_pursuit_weights m_w;
  std::uint64_t m_steps = 0;
  std::uint64_t m_reached = 0;
  double m_abs_angle_sum_deg = 0.0;
  double m_time_to_reach_sum_s = 0.0;
  double m_spawn_time_s = 0.0;
};

}  // namespace gnp::fitness

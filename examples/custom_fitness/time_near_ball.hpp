#pragma once
// `time-near-ball`: an example fitness function written outside the framework. It scores the
// fraction of the episode's steps that end with the ball centre within `radius_m` of the robot
// centre (score in [0, 1]; 0 for an episode with no steps). Objectives: near_fraction (the
// score; NaN without steps) and time_near_s (the time those steps last, s).
//
// Everything a fitness function needs is here: derive from gnp::fitness::fitness_function,
// accumulate in observe() without allocating, reset in begin(), report in finish(), and register
// an id with a parameter schema from the source file (time_near_ball.cpp).

#include <cstdint>

#include "fitness/fitness_function.hpp"

namespace example {

class time_near_ball final : public gnp::fitness::fitness_function {
 public:
  /// `radius_m` > 0.
  explicit time_near_ball(double radius_m) : m_radius_m(radius_m) {}

  std::vector<std::string> objective_names() const override {
    return {"near_fraction", "time_near_s"};
  }
  void begin() override;
  void observe(const gnp::sim::observation& before, const gnp::sim::command& cmd,
               const gnp::sim::observation& after) noexcept override;
  gnp::fitness::episode_score finish() override;
  gnp::fitness::fitness_function_ptr clone() const override {
    return std::make_unique<time_near_ball>(*this);
  }

 private:
  double m_radius_m;
  std::uint64_t m_steps = 0;
  std::uint64_t m_near_steps = 0;
  double m_near_s = 0.0;
};

}  // namespace example

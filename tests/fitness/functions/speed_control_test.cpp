#include "fitness/functions/speed_control.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp::fitness {
namespace {

constexpr double speed_dt = 0.1;

sim::observation at(int step, double speed_mps, double turn_dps = 0.0) {
  sim::observation o;
  o.step = static_cast<std::uint64_t>(step);
  o.time_s = step * speed_dt;
  o.speed_mps = speed_mps;
  o.turn_rate_dps = turn_dps;
  return o;
}

// Scores an episode whose step t ends with speed v[t] and turn rate w[t].
episode_score run_speed(fitness_function& f, const std::vector<double>& v,
                        const std::vector<double>& w = {}) {
  f.begin();
  sim::observation before = at(0, 0.0);
  for (std::size_t t = 0; t < v.size(); ++t) {
    const sim::observation after = at(static_cast<int>(t) + 1, v[t], w.empty() ? 0.0 : w[t]);
    f.observe(before, {}, after);
    before = after;
  }
  return f.finish();
}

fitness_function_ptr make_speed(const nlohmann::json& params = nlohmann::json::object()) {
  return fitness_function_registry().create({{"id", "speed-control"}, {"params", params}}, "f");
}

TEST(SpeedControl, ForwardAtTargetScoresOneAndStoppingZero) {
  auto f = make_speed();
  EXPECT_DOUBLE_EQ(run_speed(*f, {0.5, 0.6, 0.9, 0.5}).score, 1.0);
  const episode_score stopped = run_speed(*f, {0.0, 0.0, 0.01, -0.02});
  EXPECT_DOUBLE_EQ(stopped.score, 0.0);
  EXPECT_DOUBLE_EQ(stopped.objectives[1], 1.0);  // stopped_fraction
  // Half the target speed earns half the credit.
  EXPECT_DOUBLE_EQ(run_speed(*f, {0.25, 0.25}).score, 0.5);
  // Stopping half the time scores lower than driving on.
  EXPECT_LT(run_speed(*f, {0.5, 0.0, 0.5, 0.0}).score, run_speed(*f, {0.5, 0.5, 0.5, 0.5}).score);
}

TEST(SpeedControl, ReversingAndDitheringArePenalised) {
  auto f = make_speed();
  // Two forward steps, two reversing: C = (1 + 1 + 0 + 0) / 4, F_rev = 1/2, one speed sign
  // change in 0.4 s.
  const episode_score rev = run_speed(*f, {0.5, 0.5, -0.5, -0.5});
  const double d = 1.0 / 0.4;
  EXPECT_DOUBLE_EQ(rev.score, 0.5 * (1.0 - 0.5) / (1.0 + 0.2 * d));
  EXPECT_DOUBLE_EQ(rev.objectives[0], 0.0);  // mean_speed_mps
  EXPECT_DOUBLE_EQ(rev.objectives[2], 0.5);  // reverse_fraction
  EXPECT_DOUBLE_EQ(rev.objectives[3], d);    // sign_changes_per_s

  // Steering left and right every step scores lower than a steady curve at the same speed.
  const std::vector<double> v(10, 0.5);
  std::vector<double> zigzag, steady(10, 90.0);
  for (int t = 0; t < 10; ++t)
    zigzag.push_back(t % 2 == 0 ? 90.0 : -90.0);
  const episode_score z = run_speed(*f, v, zigzag);
  EXPECT_DOUBLE_EQ(run_speed(*f, v, steady).score, 1.0);
  EXPECT_DOUBLE_EQ(z.objectives[3], 9.0 / 1.0);
  EXPECT_DOUBLE_EQ(z.score, 1.0 / (1.0 + 0.2 * 9.0));
  // Turn rates inside the dead band have no sign.
  std::vector<double> small;
  for (int t = 0; t < 10; ++t)
    small.push_back(t % 2 == 0 ? 20.0 : -20.0);
  EXPECT_DOUBLE_EQ(run_speed(*f, v, small).score, 1.0);
}

TEST(SpeedControl, ParametersChangeTheFormula) {
  auto f = make_speed({{"target_mps", 1.0}, {"dither_weight", 0.0}, {"reverse_weight", 0.0}});
  EXPECT_DOUBLE_EQ(run_speed(*f, {0.5, 1.0, -1.0, 0.5}).score, (0.5 + 1.0 + 0.0 + 0.5) / 4.0);
  // No steps: 0, objectives undefined.
  f->begin();
  const episode_score none = f->finish();
  EXPECT_DOUBLE_EQ(none.score, 0.0);
  EXPECT_TRUE(std::isnan(none.objectives[0]));
}

TEST(SpeedControl, RefusesBadParametersByName) {
  auto error_of = [](const nlohmann::json& p) -> std::string {
    try {
      make_speed(p);
    } catch (const input_error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of({{"reverse_weight", 2.0}}).find("f.params.reverse_weight"), std::string::npos);
  EXPECT_NE(error_of({{"target_mps", 0.0}}).find("f.params.target_mps"), std::string::npos);
  EXPECT_NE(error_of({{"dither_weight", -1.0}}).find("f.params.dither_weight"), std::string::npos);
}

}  // namespace
}  // namespace gnp::fitness

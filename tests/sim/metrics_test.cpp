#include "sim/metrics.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gnp::sim {
namespace {

observation at(double angle_deg, double speed_mps) {
  observation o;
  o.ball_angle_deg = angle_deg;
  o.speed_mps = speed_mps;
  o.wall_clearance_m = 0.5;
  return o;
}

TEST(Metrics, StreamsCountsAndMeans) {
  metrics_options opt;
  opt.windows = {2, 3};
  metrics_accumulator acc(opt);
  acc.begin(7, 6, 0.5);
  // Angles -10, 20, -30, 40, 50, -60; speeds +, +, -, -, 0 (ignored), +.
  const double angles[] = {-10, 20, -30, 40, 50, -60};
  const double speeds[] = {0.2, 0.4, -0.2, -0.1, 0.0, 0.3};
  for (int i = 0; i < 6; ++i) {
    observation o = at(angles[i], speeds[i]);
    o.events.ball_reached = i == 2 || i == 5;
    o.events.wall_contact = i == 1 || i == 2 || i == 4;
    o.wall_clearance_m = i >= 4 ? 0.01 : 0.2;
    o.events.ball_contact = i == 2;
    acc.add(o);
  }
  const episode_metrics m = acc.finish(robot_state::at(0.1, 0.2, 0.0), ball_state{0.3, 0.4, 0, 0});
  EXPECT_EQ(m.episode_index, 7u);
  EXPECT_EQ(m.steps, 6u);
  EXPECT_EQ(m.time_s, 3.0);
  EXPECT_EQ(m.balls_reached, 2u);
  // Reached after 3 steps (1.5 s) and after 3 more (1.5 s).
  EXPECT_DOUBLE_EQ(m.mean_time_to_reach_s(), 1.5);
  EXPECT_DOUBLE_EQ(m.mean_abs_ball_angle_deg(), 210.0 / 6.0);
  ASSERT_EQ(m.windows.size(), 2u);
  EXPECT_EQ(m.windows[0].mean_abs_ball_angle_deg, (std::vector<double>{15.0, 35.0, 55.0}));
  EXPECT_EQ(m.windows[1].mean_abs_ball_angle_deg, (std::vector<double>{20.0, 50.0}));
  EXPECT_EQ(m.wall_contacts, 2u);  // onsets at steps 1 and 4
  EXPECT_EQ(m.wall_contact_steps, 3u);
  EXPECT_EQ(m.close_to_wall_steps, 2u);
  EXPECT_EQ(m.ball_contacts, 1u);
  EXPECT_EQ(m.reversals, 2u);  // + to -, then - to + across the stop
  EXPECT_DOUBLE_EQ(m.distance_m, (0.2 + 0.4 + 0.2 + 0.1 + 0.0 + 0.3) * 0.5);
  EXPECT_DOUBLE_EQ(m.mean_speed_mps(), m.distance_m / 3.0);
  EXPECT_EQ(m.final_robot.x_m, 0.1);
}

TEST(Metrics, JsonAndSummary) {
  metrics_accumulator acc;
  acc.begin(0, 100, 0.1);
  for (int i = 0; i < 100; ++i) {
    observation o = at(i % 2 == 0 ? 10.0 : -30.0, 0.5);
    o.events.ball_reached = i == 49;
    acc.add(o);
  }
  const episode_metrics a = acc.finish({}, {});
  acc.begin(1, 100, 0.1);
  for (int i = 0; i < 50; ++i)
    acc.add(at(90.0, 0.0));
  const episode_metrics b = acc.finish({}, {});
  const nlohmann::json ja = to_json(a);
  EXPECT_EQ(ja.at("balls_reached"), 1);
  EXPECT_DOUBLE_EQ(ja.at("mean_time_to_reach_s").get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(ja.at("mean_abs_ball_angle_deg").get<double>(), 20.0);
  EXPECT_EQ(ja.at("mean_abs_ball_angle_deg_per_window").at("50").size(), 2u);
  EXPECT_TRUE(to_json(b).at("mean_time_to_reach_s").is_null());
  const nlohmann::json s = summarize({a, b});
  EXPECT_EQ(s.at("episodes"), 2);
  EXPECT_DOUBLE_EQ(s.at("balls_reached").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(s.at("mean_time_to_reach_s").get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(s.at("mean_abs_ball_angle_deg").get<double>(), (2000.0 + 4500.0) / 150.0);
  // Window entry 0 averages both episodes, entry 1 only the first (the second is too short).
  const auto w = s.at("mean_abs_ball_angle_deg_per_window").at("50");
  EXPECT_DOUBLE_EQ(w[0].get<double>(), (20.0 + 90.0) / 2.0);
  EXPECT_DOUBLE_EQ(w[1].get<double>(), 20.0);
  EXPECT_NEAR(s.at("mean_speed_mps").get<double>(), 5.0 / 15.0, 1e-12);
}

}  // namespace
}  // namespace gnp::sim

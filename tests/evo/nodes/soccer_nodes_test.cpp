#include "evo/nodes/soccer_nodes.hpp"

#include <gtest/gtest.h>

#include "sim/controllers/pursue.hpp"

namespace gnp::evo {
namespace {

node_function_ptr make(const nlohmann::json& spec) {
  return node_function_registry().create(spec, "node");
}

TEST(SoccerNodes, JudgmentsHaveTheDocumentedBranches) {
  EXPECT_EQ(make("ball_angle")->branches(), 5);
  EXPECT_EQ(make("ball_distance")->branches(), 3);
  EXPECT_EQ(make("wall_distance")->branches(), 3);
  EXPECT_EQ(make("wall_angle")->branches(), 5);
  EXPECT_EQ(make("heading")->branches(), 4);
  EXPECT_EQ(make({{"id", "ball_distance"}, {"params", {{"thresholds", {0.3}}}}})->branches(), 2);
  for (const char* id : {"ball_angle", "ball_distance", "wall_distance", "wall_angle", "heading"})
    EXPECT_EQ(make(id)->type(), node_type::judgment);
}

TEST(SoccerNodes, JudgmentsMeasureTheirSensor) {
  sim::observation o;
  o.ball_angle_deg = -20;
  o.ball_distance_m = 0.3;
  o.wall_distance_m = 0.05;
  o.wall_angle_deg = 100;
  o.heading_deg = -170;
  EXPECT_EQ(make("ball_angle")->measure(o), -20);
  EXPECT_EQ(make("ball_distance")->measure(o), 0.3);
  EXPECT_EQ(make("wall_distance")->measure(o), 0.05);
  EXPECT_EQ(make("wall_angle")->measure(o), 100);
  // Heading -170 is west: (-170 + 45) mod 360 = 235, between 180 and 270.
  EXPECT_EQ(make("heading")->measure(o), 235);
  o.heading_deg = 30;
  EXPECT_EQ(make("heading")->measure(o), 75);
  o.heading_deg = 180;
  EXPECT_EQ(make("heading")->measure(o), 225);
}

TEST(SoccerNodes, ProcessingNodesAct) {
  sim::observation o;
  sim::command c;
  make("forward_fast")->process(o, 0.5, c);
  EXPECT_EQ(c, sim::command::steer(0.9, 0.0));
  make("forward_slow")->process(o, 1.0, c);
  EXPECT_DOUBLE_EQ(c.speed_mps, 0.25);
  make("turn_right_small")->process(o, 0.0, c);
  EXPECT_DOUBLE_EQ(c.speed_mps, 0.25);
  EXPECT_DOUBLE_EQ(c.steer_deg, -3.0);
  make("stop")->process(o, 0.5, c);
  EXPECT_EQ(c, sim::command::stop());
  make("reverse")->process(o, 0.5, c);
  EXPECT_EQ(c, sim::command::steer(-0.3, 0.0));
  c = sim::command::wheels(0.2, 0.4);
  make("turn_left_large")->process(o, 0.5, c);
  EXPECT_EQ(c.mode, sim::command_mode::steer);
  EXPECT_DOUBLE_EQ(c.speed_mps, 0.3);
  EXPECT_EQ(c.steer_deg, 12.0);
  EXPECT_FALSE(make("stop")->uses_param());
  EXPECT_TRUE(make("forward_medium")->uses_param());
}

TEST(SoccerNodes, TheControllerNodeRunsARegisteredController) {
  auto node = make({{"id", "controller"}, {"params", {{"controller", "pursue"}}}});
  EXPECT_EQ(node->type(), node_type::processing);
  sim::pursue_controller reference(0.6, 0.3, 20.0, 90.0);
  node->reset({});
  auto copy = node->clone();
  for (const double angle : {0.0, 30.0, -45.0, 170.0}) {
    sim::observation o;
    o.ball_angle_deg = angle;
    sim::command c;
    node->process(o, 0.5, c);
    EXPECT_EQ(c, reference.act(o));
    sim::command d;
    copy->process(o, 0.5, d);
    EXPECT_EQ(d, c);
  }
  EXPECT_THROW(make({{"id", "controller"}, {"params", {{"controller", "nobody"}}}}), input_error);
}

}  // namespace
}  // namespace gnp::evo

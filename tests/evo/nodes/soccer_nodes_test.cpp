#include "evo/nodes/soccer_nodes.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sim/controllers/pursue.hpp"

namespace gnp::evo {
namespace {

node_function_ptr make(const nlohmann::json& spec) {
  return node_function_registry().create(spec, "node");
}

TEST(SoccerNodes, JudgmentsHaveTheDocumentedBranches) {
  EXPECT_EQ(make("ball-angle")->branches(), 5);
  EXPECT_EQ(make("ball-distance")->branches(), 3);
  EXPECT_EQ(make("wall-distance")->branches(), 3);
  EXPECT_EQ(make("wall-angle")->branches(), 5);
  EXPECT_EQ(make("heading")->branches(), 4);
  EXPECT_EQ(make("ball-wall-distance")->branches(), 3);
  EXPECT_EQ(make({{"id", "ball-distance"}, {"params", {{"thresholds", {0.3}}}}})->branches(), 2);
  for (const char* id : {"ball-angle", "ball-distance", "wall-distance", "wall-angle",
                         "ball-wall-distance", "heading"})
    EXPECT_EQ(make(id)->type(), node_type::judgment);
}

TEST(SoccerNodes, JudgmentsMeasureTheirSensor) {
  sim::observation o;
  o.ball_angle_deg = -20;
  o.ball_distance_m = 0.3;
  o.wall_distance_m = 0.05;
  o.wall_angle_deg = 100;
  o.heading_deg = -170;
  EXPECT_EQ(make("ball-angle")->measure(o), -20);
  EXPECT_EQ(make("ball-distance")->measure(o), 0.3);
  EXPECT_EQ(make("wall-distance")->measure(o), 0.05);
  EXPECT_EQ(make("wall-angle")->measure(o), 100);
  // Heading -170 is west: (-170 + 45) mod 360 = 235, between 180 and 270.
  EXPECT_EQ(make("heading")->measure(o), 235);
  o.heading_deg = 30;
  EXPECT_EQ(make("heading")->measure(o), 75);
  o.heading_deg = 180;
  EXPECT_EQ(make("heading")->measure(o), 225);
}

TEST(SoccerNodes, BallWallDistanceIsTheBallsGapToTheRobotsNearestWall) {
  const auto j = make("ball-wall-distance");
  const auto branch = [&j](const sim::observation& obs) {
    const auto t = j->thresholds();
    return std::upper_bound(t.begin(), t.end(), j->measure(obs)) - t.begin();
  };
  sim::observation o;
  // The nearest wall 0.40 m away dead ahead; a ball 0.35 m ahead lies 0.05 m from it.
  o.wall_distance_m = 0.40;
  o.wall_angle_deg = 0;
  o.ball_distance_m = 0.35;
  o.ball_angle_deg = 0;
  EXPECT_NEAR(j->measure(o), 0.05, 1e-12);
  EXPECT_EQ(branch(o), 0);
  // The same ball seen at 60 deg from the wall's normal is 0.175 m closer to it than the robot.
  o.ball_angle_deg = 60;
  EXPECT_NEAR(j->measure(o), 0.225, 1e-12);
  EXPECT_EQ(branch(o), 1);
  // Behind the robot, away from the wall: the gap grows past the robot's own distance.
  o.wall_angle_deg = 90;
  o.ball_angle_deg = -90;
  EXPECT_NEAR(j->measure(o), 0.75, 1e-12);
  EXPECT_EQ(branch(o), 2);
  // A ball reported beyond the wall line (sensor rounding at a contact) reads as at the wall.
  o.ball_angle_deg = 90;
  o.ball_distance_m = 0.45;
  EXPECT_EQ(j->measure(o), 0.0);
}

TEST(SoccerNodes, ProcessingNodesAct) {
  sim::observation o;
  sim::command c;
  make("forward-fast")->process(o, 0.5, c);
  EXPECT_EQ(c, sim::command::steer(0.9, 0.0));
  make("forward-slow")->process(o, 1.0, c);
  EXPECT_DOUBLE_EQ(c.speed_mps, 0.25);
  make("turn-right-small")->process(o, 0.0, c);
  EXPECT_DOUBLE_EQ(c.speed_mps, 0.25);
  EXPECT_DOUBLE_EQ(c.steer_deg, -3.0);
  make("stop")->process(o, 0.5, c);
  EXPECT_EQ(c, sim::command::stop());
  make("reverse")->process(o, 0.5, c);
  EXPECT_EQ(c, sim::command::steer(-0.3, 0.0));
  c = sim::command::wheels(0.2, 0.4);
  make("turn-left-large")->process(o, 0.5, c);
  EXPECT_EQ(c.mode, sim::command_mode::steer);
  EXPECT_DOUBLE_EQ(c.speed_mps, 0.3);
  EXPECT_EQ(c.steer_deg, 12.0);
  EXPECT_FALSE(make("stop")->uses_param());
  EXPECT_TRUE(make("forward-medium")->uses_param());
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

nlohmann::json learning_node(const nlohmann::json& reward) {
  return {{"id", "controller"},
          {"params",
           {{"controller",
             {{"id", "fuzzy-rl"},
              {"params",
               {{"mode", "learning"},
                {"learner", {{"alpha", 0.5}, {"policy", {{"schedule", {{"start", 0.0}}}}}}}}}}},
            {"reward", reward}}}};
}

sim::observation facing(double angle) {
  sim::observation o;
  o.ball_angle_deg = angle;
  o.ball_distance_m = 0.5;
  return o;
}

/// The node's controller state after it drives `drives` steps of three, each rewarded `reward`
/// by the episode; in the other steps another node drives.
nlohmann::json learned(const nlohmann::json& reward_spec, double reward, int drives) {
  auto node = make(learning_node(reward_spec));
  node->reset({});
  EXPECT_TRUE(node->learns());
  for (int step = 0; step < 3; ++step) {
    sim::command c;
    if (step < drives) node->process(facing(40.0 - 20.0 * step), 0.5, c);
    node->learn(facing(30.0 - 20.0 * step), reward);
  }
  return dynamic_cast<const controller_node&>(*node).controller().to_json();
}

TEST(SoccerNodes, ALearningControllerNodeLearnsFromTheStepsItDroveOnly) {
  const nlohmann::json before = [] {
    auto node = make(learning_node(nullptr));
    return dynamic_cast<const controller_node&>(*node).controller().to_json();
  }();
  // Rewarded by the episode: what it learns depends on the episode's reward.
  EXPECT_NE(learned(nullptr, 1.0, 3), before);
  EXPECT_NE(learned(nullptr, 1.0, 3), learned(nullptr, -1.0, 3));
  // Steps another node drove teach it nothing.
  EXPECT_EQ(learned(nullptr, 1.0, 0), before);
  EXPECT_NE(learned(nullptr, 1.0, 1), learned(nullptr, 1.0, 3));
  // With a reward of its own the episode's reward is ignored.
  const nlohmann::json own = "pursuit";
  EXPECT_NE(learned(own, 1.0, 3), before);
  EXPECT_EQ(learned(own, 1.0, 3), learned(own, -1.0, 3));
  // A frozen controller does not learn.
  auto frozen = make({{"id", "controller"}, {"params", {{"controller", "fuzzy-rl"}}}});
  frozen->reset({});
  EXPECT_FALSE(frozen->learns());
}

TEST(SoccerNodes, TheTrainingRewardNeedsATrainedController) {
  try {
    make(learning_node("training"));
    FAIL() << "accepted";
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "node.params.reward");
    EXPECT_NE(std::string(e.what()).find("needs a trained controller, got 'fuzzy-rl'"),
              std::string::npos)
        << e.what();
  }
  try {
    make(learning_node("no-such-reward"));
    FAIL() << "accepted";
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "node.params.reward.id");
  }
  const auto resolved = node_function_registry().resolve(
      {{"id", "controller"},
       {"params",
        {{"controller",
          {{"id", "trained"},
           {"params",
            {{"mode", "learning"},
             {"train", {{"reward", {{"id", "wall-avoidance"}}}, {"steps", 100}}}}}}},
         {"reward", "training"}}}},
      "node");
  EXPECT_EQ(resolved.at("params").at("reward").at("id"), "wall-avoidance");
}

}  // namespace
}  // namespace gnp::evo

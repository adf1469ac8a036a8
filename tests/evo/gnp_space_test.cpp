#include "evo/gnp_space.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/evo/test_util.hpp"

namespace gnp::evo {
namespace {

using namespace test;

std::string error_of(const char* params) {
  try {
    space_from(params);
  } catch (const input_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(GnpSpace, DefaultsGiveTheSoccerLibrary) {
  const gnp_space s(nlohmann::json::object());
  EXPECT_EQ(s.library().size(), 14u);
  EXPECT_EQ(s.node_count(), 1 + 14 * 3u);
  EXPECT_EQ(s.functions_of(node_type::judgment).size(), 5u);
  EXPECT_EQ(s.functions_of(node_type::processing).size(), 9u);
  EXPECT_EQ(s.find("ball-angle")->branches, 5);
  EXPECT_EQ(s.find("heading")->branches, 4);
  EXPECT_EQ(s.find("wall-distance")->branches, 3);
  EXPECT_EQ(s.execution().step_budget, 5u);
  EXPECT_EQ(s.time_delay(node_type::processing), 5u);
  EXPECT_FALSE(s.rl().learning);
}

TEST(GnpSpace, TheEarlierFlatGnpRlKeysReadAsTheLearnerTheyMean) {
  // Runs and checkpoints of earlier versions hold these in their resolved configs.
  const gnp_space old = space_from(R"({"sub_nodes": 2, "learning": true, "epsilon": 0.2,
      "alpha": 0.3, "gamma": 0.8, "lambda": 0.5, "replacing_traces": true, "q_init": 0.25})");
  const gnp_space now = space_from(R"({"sub_nodes": 2, "learning": true, "learner": {
      "alpha": 0.3, "gamma": 0.8, "lambda": 0.5, "traces": "replacing", "initial_q": 0.25,
      "policy": {"kind": "epsilon_greedy", "schedule": {"kind": "constant", "start": 0.2}}}})");
  EXPECT_EQ(old.rl().learner, now.rl().learner);
  EXPECT_TRUE(old.rl().learning);
  EXPECT_EQ(old.rl().learner.policy.parameter(), 0.2);
}

TEST(GnpSpace, RandomGenomesAreValidAndFollowTheCounts) {
  const gnp_space s = space_from(R"({"library": [{"id": "ball-angle", "count": 2},
      "forward-fast", {"id": "controller", "name": "pursuer", "count": 1}],
      "nodes_per_function": 4, "sub_nodes": 3, "learner": {"initial_q": 0.25}})");
  EXPECT_EQ(s.node_count(), 1 + 2 + 4 + 1u);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    rng r(seed);
    const gnp_genome g = s.random(r);
    EXPECT_NO_THROW(s.validate(g));
    ASSERT_EQ(g.size(), s.node_count());
    EXPECT_EQ(g.nodes[1].subs[0].function, "ball-angle");
    EXPECT_EQ(g.nodes[3].subs[0].function, "forward-fast");
    EXPECT_EQ(g.nodes[7].subs[0].function, "pursuer");
    EXPECT_EQ(g.nodes[7].type, node_type::processing);
    for (std::size_t i = 1; i < g.size(); ++i) {
      EXPECT_EQ(g.nodes[i].subs.size(), 3u);
      EXPECT_EQ(g.nodes[i].subs[1].q, 0.25);
      EXPECT_EQ(g.nodes[i].time_delay, g.nodes[i].type == node_type::judgment ? 1u : 5u);
    }
  }
  rng a(5), b(5);
  EXPECT_EQ(s.random(a), s.random(b));
}

TEST(GnpSpace, RandomConnectionsAvoidSelfAndStart) {
  const gnp_space s = space_from(R"({"library": ["ball-angle", "stop"], "nodes_per_function": 2})");
  rng r(3);
  std::vector<int> seen(s.node_count(), 0);
  for (int k = 0; k < 4000; ++k)
    ++seen[s.random_connection(2, r)];
  EXPECT_EQ(seen[0], 0);
  EXPECT_EQ(seen[2], 0);
  for (const std::size_t i : {1u, 3u, 4u})
    EXPECT_GT(seen[i], 1100);
}

TEST(GnpSpace, ValidateChecksTheLibrary) {
  const gnp_space s = space_from(R"({"library": ["ball-distance", "stop", "ball-angle"],
                                     "nodes_per_function": 1})");
  gnp_genome g;
  g.nodes = {start(1), node(node_type::judgment, 1, {sub("ball-distance", {2, 3, 2})}),
             node(node_type::processing, 5, {sub("stop", {1})}),
             node(node_type::judgment, 1, {sub("ball-angle", {1, 2, 1, 2, 1})})};
  EXPECT_NO_THROW(s.validate(g));
  auto bad = g;
  bad.nodes[2].subs[0].function = "fly";
  EXPECT_THROW(s.validate(bad), input_error);
  try {
    bad = g;
    bad.nodes[3].subs[0].function = "ball-distance";
    s.validate(bad);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "nodes[3].subs[0].connections: 'ball-distance' has 3 branches, got 5 connections");
  }
  try {
    bad = g;
    bad.nodes[2].subs[0].function = "ball-distance";
    s.validate(bad);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("nodes[2].subs[0].function: 'ball-distance' is a "
                                         "judgment function in a processing node"),
              std::string::npos);
  }
}

TEST(GnpSpace, RejectsBadParameters) {
  EXPECT_NE(error_of(R"({"library": ["fly"]})").find("library[0].id: unknown node function 'fly'"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"library": ["ball-angle"]})").find("needs at least one processing"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"library": ["stop", "stop"]})").find("library[1].name: 'stop' is used"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"library": [{"id": "stop", "colour": 1}]})").find("library[0].colour"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"library": [{"id": "stop", "count": -1}]})").find("library[0].count"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"sub_nodes": 0})").find("sub_nodes"), std::string::npos);
  EXPECT_NE(error_of(R"({"learner": {"alpha": 2}})").find("learner.alpha: must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"epsilon": 0.1, "learner": {}})")
                .find("epsilon: is the earlier form of learner.policy; give learner only"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"epsilon": 2})").find("epsilon: must be a number in [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"library": [{"id": "ball-angle", "params": {"thresholds": [3, 1]}},
                                     "stop"]})")
                .find("library[0].params.thresholds[1]: thresholds must be strictly ascending"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"library": [{"id": "stop", "count": 1}]})").find("at least 2 are needed"),
            std::string::npos);
  // Validates, but could never act: refused.
  EXPECT_EQ(error_of(R"({"library": ["ball-angle", {"id": "stop", "count": 0}]})"),
            "library: gives no processing node: every processing function has count 0");
}

}  // namespace
}  // namespace gnp::evo

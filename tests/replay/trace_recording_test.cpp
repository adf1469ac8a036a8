#include "replay/trace_recording.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sim/episode.hpp"
#include "tests/replay/test_util.hpp"

namespace gnp::replay {
namespace {

TEST(TraceRecording, RecordsTheNodesEachStepRan) {
  const auto r = test::record_steering(400, 2);
  ASSERT_EQ(r.trace.episodes.size(), 2u);
  EXPECT_EQ(r.trace.controller.at("spec"), "steering");
  EXPECT_EQ(r.trace.controller.at("graph"), evo::structure_json(test::steering()));
  // Independently: the same program, observed by its visit counters.
  const evo::gnp_space space(nlohmann::json::parse(test::k_library));
  for (std::size_t e = 0; e < 2; ++e) {
    evo::gnp_program p(space, test::steering());
    sim::episode_options o;
    o.steps = 400;
    sim::episode_runner runner(sim::world_def{}, o);
    const auto sc = sim::scenario_registry().create("centre", "scenario", sim::world_def{});
    const sim::episode_metrics m = runner.run(*sc, p, 1, e);
    std::vector<std::uint64_t> counted(6, 0);
    const auto& steps = r.trace.episodes[e].steps;
    EXPECT_TRUE(steps[0].nodes.empty());
    for (std::size_t i = 1; i < steps.size(); ++i) {
      // The judgment, then the action it chose.
      ASSERT_EQ(steps[i].nodes.size(), 2u) << i;
      EXPECT_EQ(steps[i].nodes[0], 1u);
      EXPECT_GE(steps[i].nodes[1], 2u);
      EXPECT_LE(steps[i].nodes[1], 4u);
      for (const std::uint32_t n : steps[i].nodes)
        ++counted[n];
    }
    counted[0] = 1;  // the episode's start
    EXPECT_EQ(counted, p.node_visits());
    // The trace's metrics are the episode's.
    EXPECT_EQ(r.trace.episodes[e].metrics, sim::to_json(m));
  }
}

TEST(TraceRecording, WithoutAGraphNoNodesAndControllersDescribeTheirChoice) {
  static const evo::gnp_space space(nlohmann::json::parse(test::k_library));
  const auto gnp = test::record(std::make_unique<evo::gnp_program>(space, test::steering()),
                                "steering", nullptr, "centre", 20);
  for (const auto& s : gnp.trace.episodes[0].steps)
    EXPECT_TRUE(s.nodes.empty());
  EXPECT_FALSE(gnp.trace.controller.contains("graph"));

  const auto flc = test::record(sim::controller_registry().create("flc-pursuit", "c"),
                                "flc-pursuit", nullptr, "centre", 20);
  const auto& steps = flc.trace.episodes[0].steps;
  EXPECT_EQ(steps[0].action, "");
  for (std::size_t i = 1; i < steps.size(); ++i)
    EXPECT_EQ(steps[i].action.rfind("rule ", 0), 0u) << steps[i].action;
}

TEST(TraceRecording, TheTextIsTheTraceFile) {
  const auto r = test::record_steering(30);
  const sim::trace_document again = sim::parse_trace(nlohmann::json::parse(r.text));
  ASSERT_EQ(again.episodes.size(), 1u);
  EXPECT_EQ(again.episodes[0].steps.size(), 31u);
  EXPECT_EQ(again.seed, 1);
  EXPECT_EQ(again.scenario, "centre");
}

TEST(TraceRecording, RefusesAnInvalidWorld) {
  auto ctrl = sim::controller_registry().create("flc-pursuit", "c");
  recording r;
  const auto sc = sim::scenario_registry().create("centre", "scenario", r.world);
  r.scenario = sc.get();
  r.controller = ctrl.get();
  r.world.field_width_m = 0.0;
  EXPECT_THROW(record_trace(r), input_error);
}

}  // namespace
}  // namespace gnp::replay

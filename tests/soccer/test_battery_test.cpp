#include "soccer/test_battery.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/problem.hpp"
#include "sim/controller.hpp"

namespace gnp::soccer {
namespace {

using nlohmann::json;

const evo::gnp_space& space() {
  static const evo::gnp_space s(json::parse(R"({"sub_nodes": 2, "learning": true,
                                                 "learner": {"policy": {"schedule": {"start": 0.2}}},
                                                 "fuzzy_judgments": true})"));
  return s;
}

soccer_problem problem(const char* params) {
  const auto resolved = problem_registry<evo::gnp_genome>().resolve(
      {{"id", "soccer"}, {"params", json::parse(params)}}, "problem");
  return soccer_problem(resolved.at("params"), space());
}

TEST(TestBattery, EpisodesAreAFixedScenariosStartsElseTheProblems) {
  const soccer_problem p = problem(R"({"episodes": 3, "episode": {"steps": 120}})");
  const test_battery b(p, {"test-set", "close-to-wall-1"}, std::nullopt, "scenarios");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.scenario_id(0), "test-set");
  EXPECT_EQ(b.episodes(0), 20u);
  EXPECT_EQ(b.episodes(1), 3u);
  const test_battery asked(p, {"test-set"}, 2, "scenarios");
  EXPECT_EQ(asked.episodes(0), 2u);
  EXPECT_THROW(test_battery(p, {"no-such-scenario"}, std::nullopt, "scenarios"), input_error);
}

TEST(TestBatteryParallel, EveryControllerMeetsTheStartsOfTheTestSeedOnly) {
  const soccer_problem p = problem(R"({"episodes": 2, "episode": {"steps": 150}})");
  const test_battery b(p, {"close-to-wall-1", "test-set"}, 2, "scenarios");
  const auto pursue = sim::controller_registry().create("pursue", "c");
  const auto stop = sim::controller_registry().create("flc-pursuit", "c");
  rng r(4);
  const evo::gnp_genome g = space().random(r);
  const auto program = test_program(space(), g, p.rl(), false);
  EXPECT_FALSE(program->learns());
  const auto a = b.run({pursue.get(), stop.get(), program.get()}, 7, 2);
  const auto serial = b.run({pursue.get(), stop.get(), program.get()}, 7, 1);
  ASSERT_EQ(a.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t s = 0; s < 2; ++s) {
      EXPECT_EQ(a[c][s].result.fitness, serial[c][s].result.fitness);
      EXPECT_EQ(sim::summarize(a[c][s].episodes), sim::summarize(serial[c][s].episodes));
    }
  // The same program alone, or as another controller's neighbour, scores the same: nothing of
  // its position enters the test (its fuzzy judgments draw from the battery's streams).
  const auto alone = b.run({program.get()}, 7, 1);
  EXPECT_EQ(sim::summarize(alone[0][0].episodes), sim::summarize(a[2][0].episodes));
  const auto copy = test_program(space(), g, p.rl(), false);
  EXPECT_EQ(b.run({copy.get()}, 7, 1)[0][1].result.fitness, a[2][1].result.fitness);
  // Another test seed, other starts.
  const auto other = b.run({pursue.get()}, 8, 1);
  EXPECT_NE(sim::summarize(other[0][0].episodes), sim::summarize(a[0][0].episodes));
  // Online, the program learns with the run's settings.
  EXPECT_TRUE(test_program(space(), g, p.rl(), true)->learns());
}

TEST(TestBattery, TheAllScopePoolsEveryEpisode) {
  const soccer_problem p = problem(R"({"episodes": 2, "episode": {"steps": 150}})");
  const test_battery b(p, {"close-to-wall-1", "close-to-wall-2"}, 3, "scenarios");
  const auto pursue = sim::controller_registry().create("pursue", "c");
  const auto runs = b.run({pursue.get()}, 1, 1);
  const auto scopes = b.scopes(runs[0]);
  ASSERT_EQ(scopes.size(), 3u);
  EXPECT_EQ(scopes[0].scenario, "close-to-wall-1");
  EXPECT_EQ(scopes[0].fitness, runs[0][0].result.fitness);
  EXPECT_EQ(scopes[2].scenario, "all");
  EXPECT_EQ(scopes[2].episodes, 6u);
  double sum = 0.0;
  for (const auto& r : runs[0])
    for (const auto& s : r.scores)
      sum += s.score;
  EXPECT_DOUBLE_EQ(scopes[2].fitness, sum / 6.0);
  std::vector<sim::episode_metrics> all = runs[0][0].episodes;
  all.insert(all.end(), runs[0][1].episodes.begin(), runs[0][1].episodes.end());
  EXPECT_EQ(scopes[2].metrics, sim::summarize(all));
}

}  // namespace
}  // namespace gnp::soccer

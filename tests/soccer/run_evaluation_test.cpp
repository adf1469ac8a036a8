#include "soccer/run_evaluation.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/experiment.hpp"
#include "core/json_io.hpp"
#include "sim/metrics.hpp"
#include "soccer/run_directory.hpp"
#include "soccer/test_battery.hpp"

namespace gnp::soccer {
namespace {

nlohmann::json small_config() {
  return nlohmann::json::parse(R"({
    "seed": 3, "population_size": 8,
    "genome": {"id": "gnp", "params": {"nodes_per_function": 1, "sub_nodes": 2, "learning": true}},
    "problem": {"id": "soccer", "params": {"episodes": 1, "episode": {"steps": 120}}},
    "pipeline": [{"id": "evaluate"}, {"id": "log"}, {"id": "checkpoint"},
      {"id": "select", "params": {"tournament_size": 2}},
      {"id": "vary", "params": {"elites": 1, "crossover_offspring": 3, "mutation_offspring": 4,
        "crossover": "gnp-crossover", "mutation": "gnp-mutation"}}],
    "stop": {"generations": 2}})");
}

std::filesystem::path make_run() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gnp-top-k-test-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "checkpoints");
  const auto resolved = resolve_config(small_config());
  write_file_atomic(dir / "config.json", dump_pretty(resolved));
  run_request req;
  req.settings.dir = dir;
  req.settings.quiet = true;
  req.threads = 2;
  make_experiment(resolved)->run(req);
  return dir;
}

TEST(RunEvaluationParallel, TopKOfTheNewestCheckpointOnTheTestSet) {
  const auto dir = make_run();
  top_k_options o;
  o.k = 3;
  o.scenario = {{"id", "test-set"}, {"params", {{"count", 4}}}};
  o.threads = 2;
  const top_k_result a = evaluate_top_k(dir, o);
  EXPECT_EQ(a.generation, 1u);
  EXPECT_EQ(a.episodes, 4u);
  ASSERT_EQ(a.rows.size(), 3u);
  EXPECT_GE(a.rows[0].training_fitness, a.rows[1].training_fitness);
  EXPECT_GE(a.rows[1].training_fitness, a.rows[2].training_fitness);
  EXPECT_EQ(a.rows[0].test.episodes.size(), 4u);
  o.threads = 1;
  const top_k_result b = evaluate_top_k(dir, o);
  EXPECT_EQ(a.to_json(), b.to_json());
  // The battery's starts depend on the test seed only: rank 1 scores as the same individual
  // tested alone, and another test seed brings other starts.
  EXPECT_EQ(a.seed, 3u);
  o.k = 1;
  const top_k_result one = evaluate_top_k(dir, o);
  EXPECT_EQ(one.rows[0].test.result.fitness, a.rows[0].test.result.fitness);
  // On a seeded scenario another test seed brings other starts (test-set's are fixed).
  o.scenario = "close-to-wall-1";
  const top_k_result seeded = evaluate_top_k(dir, o);
  o.seed = 4;
  const top_k_result other = evaluate_top_k(dir, o);
  EXPECT_EQ(other.seed, 4u);
  EXPECT_NE(sim::summarize(other.rows[0].test.episodes),
            sim::summarize(seeded.rows[0].test.episodes));
  const auto j = a.to_json();
  EXPECT_EQ(j.at("rows")[0].at("metrics").at("episodes"), 4);
  EXPECT_TRUE(j.at("rows")[0].at("objectives").contains("mean_abs_ball_angle_deg"));
  std::filesystem::remove_all(dir);
}

TEST(RunEvaluation, RefusesWhatIsNotASoccerRun) {
  EXPECT_THROW(evaluate_top_k("/nonexistent-run", {}), input_error);
}

}  // namespace
}  // namespace gnp::soccer

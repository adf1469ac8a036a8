#include "soccer/soccer_problem.hpp"

#include <gtest/gtest.h>

#include "core/parallel.hpp"
#include "evo/gnp_program.hpp"

namespace gnp::soccer {
namespace {

const evo::gnp_space& space(bool learning) {
  static const evo::gnp_space plain(nlohmann::json::parse(R"({"sub_nodes": 1})"));
  static const evo::gnp_space rl(nlohmann::json::parse(R"({"sub_nodes": 2, "learning": true})"));
  return learning ? rl : plain;
}

soccer_problem make(bool learning, const char* extra = "{}") {
  nlohmann::json p = nlohmann::json::parse(R"({"episodes": 2, "episode": {"steps": 300}})");
  p.update(nlohmann::json::parse(extra));
  const auto resolved =
      problem_registry<evo::gnp_genome>().resolve({{"id", "soccer"}, {"params", p}}, "problem");
  return soccer_problem(resolved.at("params"), space(learning));
}

evo::gnp_genome genome(bool learning, std::uint64_t seed) {
  rng r(seed);
  return space(learning).random(r);
}

TEST(SoccerProblem, EvaluationIsDeterministicAndUsesTheGenerationsStarts) {
  const soccer_problem p = make(false);
  evo::gnp_genome a = genome(false, 1), b = genome(false, 2);
  const eval_context c0{5, 3, 0, tag("evaluate")}, c1{5, 3, 1, tag("evaluate")};
  const auto r1 = p.run(a, c0), r2 = p.run(a, c0);
  EXPECT_EQ(r1.result.fitness, r2.result.fitness);
  EXPECT_EQ(r1.episodes.size(), 2u);
  EXPECT_EQ(r1.episodes[0].steps, 300u);
  // Another individual of the same generation starts from the same places.
  const auto rb = p.run(b, c1);
  for (std::size_t e = 0; e < 2; ++e)
    EXPECT_EQ(rb.episodes[e].episode_index, r1.episodes[e].episode_index);
  // Another generation brings other starts: a plain GNP program then scores differently.
  const eval_context later{5, 4, 0, tag("evaluate")};
  EXPECT_NE(p.run(a, later).result.fitness, r1.result.fitness);
  EXPECT_TRUE(p.reevaluate_each_generation());
  EXPECT_EQ(p.objective_names(), (std::vector<std::string>{"balls_reached", "mean_time_to_reach_s",
                                                           "mean_abs_ball_angle_deg"}));
}

TEST(SoccerProblem, AnEvaluationNamesTheNodesItVisited) {
  const soccer_problem p = make(false);
  evo::gnp_genome g = genome(false, 3);
  const eval_context c{5, 3, 0, tag("evaluate")};
  const auto run = p.run(g, c);
  std::vector<std::uint32_t> visited;
  for (std::uint32_t i = 0; i < run.node_visits.size(); ++i)
    if (run.node_visits[i] > 0) visited.push_back(i);
  const evaluation e = p.evaluate(g, c);
  EXPECT_EQ(e.used, visited);
  EXPECT_EQ(e.fitness, run.result.fitness);
  ASSERT_FALSE(e.used.empty());
  EXPECT_EQ(e.used.front(), 0u);       // the start node
  EXPECT_LT(e.used.size(), g.size());  // a random graph does not reach every node in 600 steps
}

TEST(SoccerProblem, CommonStartsAreSharedAcrossIndividuals) {
  // The `pursue` controller as a one-node program ignores the genome's details, so two
  // individuals built around it score identically on the same generation.
  const evo::gnp_space s(nlohmann::json::parse(
      R"({"library": [{"id": "controller", "count": 2}, {"id": "stop", "count": 0}]})"));
  nlohmann::json params = {{"episodes", 2}, {"episode", {{"steps", 300}}}};
  const auto resolved =
      problem_registry<evo::gnp_genome>().resolve({{"id", "soccer"}, {"params", params}}, "p");
  const soccer_problem p(resolved.at("params"), s);
  rng r1(1), r2(2);
  evo::gnp_genome a = s.random(r1), b = s.random(r2);
  const double fa = p.evaluate(a, {9, 2, 0, tag("evaluate")}).fitness;
  const double fb = p.evaluate(b, {9, 2, 7, tag("evaluate")}).fitness;
  EXPECT_EQ(fa, fb);
  EXPECT_GT(fa, 1.0);  // pursue reaches balls
}

TEST(SoccerProblem, LearningWritesQValuesBackIntoTheGenome) {
  const soccer_problem p = make(true);
  evo::gnp_genome g = genome(true, 3);
  const evo::gnp_genome before = g;
  const auto run = p.run(g, {1, 0, 0, tag("evaluate")});
  EXPECT_NE(g, before);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t s = 0; s < g.nodes[i].subs.size(); ++s) {
      changed += g.nodes[i].subs[s].q != before.nodes[i].subs[s].q;
      EXPECT_EQ(g.nodes[i].subs[s].connections, before.nodes[i].subs[s].connections);
    }
  EXPECT_GT(changed, 3u);
  std::uint64_t visits = 0;
  for (const auto v : run.node_visits)
    visits += v;
  EXPECT_GE(visits, 600u);
  // Testing mode (learning off) leaves the genome alone.
  evo::gnp_genome h = before;
  soccer_run_options o;
  o.learning = false;
  o.epsilon = 0.0;
  p.run(h, {1, 0, 0, tag("evaluate")}, o);
  EXPECT_EQ(h, before);
  const soccer_problem off = make(true, R"({"learning": false})");
  evo::gnp_genome k = before;
  off.evaluate(k, {1, 0, 0, tag("evaluate")});
  EXPECT_EQ(k, before);
}

TEST(SoccerProblemParallel, ConcurrentEvaluationsEqualSerialOnes) {
  const soccer_problem p = make(true);
  std::vector<evo::gnp_genome> serial, parallel;
  for (std::uint64_t i = 0; i < 8; ++i)
    serial.push_back(genome(true, 10 + i));
  parallel = serial;
  std::vector<double> fs(8), fp(8);
  for (std::size_t i = 0; i < 8; ++i)
    fs[i] = p.evaluate(serial[i], {4, 1, i, tag("evaluate")}).fitness;
  parallel_executor ex(2);
  ex.for_each(8, [&](std::size_t i) {
    fp[i] = p.evaluate(parallel[i], {4, 1, i, tag("evaluate")}).fitness;
  });
  EXPECT_EQ(fs, fp);
  EXPECT_EQ(serial, parallel);
}

TEST(SoccerProblem, RejectsBadParameters) {
  auto error_of = [](const nlohmann::json& params) -> std::string {
    try {
      problem_registry<evo::gnp_genome>().create({{"id", "soccer"}, {"params", params}}, "problem",
                                                 space(false));
    } catch (const input_error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of({{"episodes", 0}}).find("problem.params.episodes"), std::string::npos);
  EXPECT_NE(error_of({{"scenario", "moon"}}).find("problem.params.scenario.id"), std::string::npos);
  EXPECT_NE(error_of({{"fitness", "fame"}}).find("problem.params.fitness.id"), std::string::npos);
  EXPECT_NE(error_of({{"episode", {{"steps", 0}}}}).find("problem.params.episode.steps"),
            std::string::npos);
}

}  // namespace
}  // namespace gnp::soccer

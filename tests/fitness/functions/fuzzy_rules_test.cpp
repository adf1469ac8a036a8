#include "fitness/functions/fuzzy_rules.hpp"

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp::fitness {
namespace {

// y = x while `gate` is on; no rule fires (y is NaN, which counts as 0) while it is off.
constexpr const char* gated_identity = R"(Engine: GatedIdentity
InputVariable: x
  enabled: true
  range: -100.000 100.000
  lock-range: false
  term: ALL Rectangle -1000.000 1000.000
InputVariable: gate
  enabled: true
  range: 0.000 1.000
  lock-range: true
  term: ON Rectangle 0.500 1.500
OutputVariable: y
  enabled: true
  range: -100.000 100.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage Automatic
  default: nan
  lock-previous: false
  term: ID Linear 1.000 0.000 0.000
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: none
  activation: General
  rule: if x is ALL and gate is ON then y is ID
)";

std::string system_file() {
  static const std::string path = [] {
    const std::string p = testing::TempDir() + "gnp_fuzzy_rules_test.fll";
    std::ofstream(p) << gated_identity;
    return p;
  }();
  return path;
}

fitness_function_ptr make_rules(nlohmann::json params) {
  if (!params.contains("file")) params["file"] = system_file();
  if (!params.contains("output")) params["output"] = "y";
  return fitness_function_registry().create({{"id", "fuzzy-rules"}, {"params", params}}, "f");
}

std::string rules_error_of(const nlohmann::json& params) {
  try {
    make_rules(params);
  } catch (const input_error& e) {
    return e.what();
  }
  return "no error";
}

struct rules_step {
  double speed_mps = 0.0;
  bool contact = false;
  double ball_distance_m = 1.0;
  bool reached = false;
};

episode_score run_rules(fitness_function& f, const std::vector<rules_step>& steps) {
  f.begin();
  sim::observation before;
  before.ball_distance_m = 1.0;
  for (const rules_step& s : steps) {
    sim::observation after = before;
    after.step += 1;
    after.time_s += 0.1;
    after.speed_mps = s.speed_mps;
    after.events.wall_contact = s.contact;
    after.ball_distance_m = s.ball_distance_m;
    after.events.ball_reached = s.reached;
    after.events.ball_respawned = s.reached;
    f.observe(before, {}, after);
    before = after;
  }
  return f.finish();
}

TEST(FuzzyRules, ScoreIsTheMeanStepOutputPlusTheReachBonus) {
  auto f = make_rules(
      {{"inputs", {{"x", "forward_speed_mps"}, {"gate", "wall_contact"}}}, {"reach_bonus", 0.5}});
  EXPECT_EQ(f->objective_names(),
            (std::vector<std::string>{"mean_step_score", "balls_reached", "mean_forward_speed_mps",
                                      "mean_wall_contact"}));
  // y = 0.2, 0.4 while touching, then no rule fires: 0.
  const episode_score s = run_rules(*f, {{0.2, true}, {0.4, true}, {0.6, false}});
  EXPECT_DOUBLE_EQ(s.score, (0.2 + 0.4 + 0.0) / 3.0);
  EXPECT_DOUBLE_EQ(s.objectives[0], 0.2);
  EXPECT_DOUBLE_EQ(s.objectives[1], 0.0);
  EXPECT_DOUBLE_EQ(s.objectives[2], 0.4);
  EXPECT_DOUBLE_EQ(s.objectives[3], 2.0 / 3.0);
  // Reaches earn the bonus; the distance is not read, so the reach step is scored too.
  const episode_score r = run_rules(*f, {{0.2, true}, {0.4, true, 0.5, true}});
  EXPECT_DOUBLE_EQ(r.score, 0.3 + 0.5);
  EXPECT_DOUBLE_EQ(r.objectives[1], 1.0);
  // No steps: no mean.
  f->begin();
  const episode_score none = f->finish();
  EXPECT_DOUBLE_EQ(none.score, 0.0);
  EXPECT_TRUE(std::isnan(none.objectives[0]));
}

TEST(FuzzyRules, ReachStepsAreLeftOutWhenTheDistanceChangeIsRead) {
  auto f = make_rules(
      {{"inputs", {{"x", "ball_approach_mps"}, {"gate", "wall_contact"}}}, {"reach_bonus", 2.0}});
  // Closing at 1 m/s, then a reach where the ball respawns 1.4 m away (a jump of the distance
  // that would score -9 m/s), then closing at 2 m/s.
  const episode_score s =
      run_rules(*f, {{0, true, 0.9}, {0, true, 1.5, true}, {0, true, 1.3}, {0, true, 1.1}});
  EXPECT_NEAR(s.objectives[0], (1.0 + 2.0 + 2.0) / 3.0, 1e-12);
  EXPECT_NEAR(s.score, 5.0 / 3.0 + 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.objectives[1], 1.0);
  // ball_distance_change_m: m per step, negative when approaching.
  auto g = make_rules({{"inputs", {{"x", "ball_distance_change_m"}, {"gate", "wall_contact"}}}});
  EXPECT_NEAR(run_rules(*g, {{0, true, 0.9}, {0, true, 1.5, true}, {0, true, 1.3}}).objectives[0],
              (-0.1 - 0.2) / 2.0, 1e-12);
}

TEST(FuzzyRules, BadMappingsAreRefusedNamingTheField) {
  const nlohmann::json ok = {{"x", "forward_speed_mps"}, {"gate", "wall_contact"}};
  EXPECT_NE(rules_error_of({{"inputs", {{"x", "speed"}, {"gate", "wall_contact"}}}})
                .find("f.params.inputs.x: unknown feature 'speed'"),
            std::string::npos);
  nlohmann::json extra = ok;
  extra["z"] = "ball_distance_m";
  EXPECT_NE(rules_error_of({{"inputs", extra}}).find("f.params.inputs.z: no input variable 'z'"),
            std::string::npos);
  EXPECT_NE(rules_error_of({{"inputs", {{"x", "forward_speed_mps"}}}})
                .find("f.params.inputs: input "
                      "variable 'gate'"),
            std::string::npos);
  EXPECT_NE(
      rules_error_of({{"inputs", {{"x", 3}, {"gate", "wall_contact"}}}}).find("f.params.inputs.x"),
      std::string::npos);
  EXPECT_NE(
      rules_error_of({{"inputs", "forward_speed_mps"}}).find("f.params.inputs: must be an object"),
      std::string::npos);
  EXPECT_NE(
      rules_error_of({{"inputs", ok}, {"output", "z"}}).find("f.params.output: no output variable"),
      std::string::npos);
  EXPECT_NE(rules_error_of({{"inputs", ok}, {"file", "no/such/system.fll"}}).find("f.params.file"),
            std::string::npos);
  EXPECT_NE(rules_error_of({{"inputs", ok}, {"reach_bonus", -1.0}}).find("f.params.reach_bonus"),
            std::string::npos);
  EXPECT_EQ(rules_error_of({{"inputs", ok}}), "no error");
}

TEST(FuzzyRules, TheWorkedExampleOfTheDocsWorks) {
  // docs/fitness.md: a config-only "cruise" fitness function from configs/fuzzy/fitness_cruise.fll.
  const auto spec = nlohmann::json::parse(R"({"id": "fuzzy-rules", "params": {
      "file": "configs/fuzzy/fitness_cruise.fll",
      "inputs": {"clearance": "wall_clearance_m", "speed": "forward_speed_mps"},
      "output": "cruise"}})");
  auto f = fitness_function_registry().create(spec, "fitness");
  auto episode = [&](double clearance_m, double speed_mps) {
    f->begin();
    sim::observation before, after;
    after.time_s = 0.1;
    after.wall_clearance_m = clearance_m;
    after.speed_mps = speed_mps;
    f->observe(before, {}, after);
    return f->finish().score;
  };
  EXPECT_DOUBLE_EQ(episode(0.5, 0.8), 1.0);   // brisk, clear of the walls
  EXPECT_DOUBLE_EQ(episode(0.5, 0.0), 0.2);   // standing in the open
  EXPECT_DOUBLE_EQ(episode(0.01, 0.8), 0.0);  // against a wall
  EXPECT_DOUBLE_EQ(episode(0.5, -0.5), 0.0);  // reversing
  EXPECT_GT(episode(0.5, 0.3), episode(0.5, 0.1));
}

}  // namespace
}  // namespace gnp::fitness

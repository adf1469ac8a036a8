#include "control/fuzzy_rl_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/reward.hpp"
#include "control/rl_fuzzified_controller.hpp"
#include "control/trainer.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "test_util.hpp"

namespace gnp::control {
namespace {

nlohmann::json learning(const char* id) {
  return {{"id", id},
          {"params",
           {{"mode", "learning"},
            {"learner", {{"alpha", 0.2}, {"policy", {{"schedule", {{"start", 0.2}}}}}}}}}};
}

TEST(FuzzyRl, GreedyByDefaultAndLearningOnRequest) {
  EXPECT_FALSE(test::make("fuzzy-rl")->learns());
  EXPECT_TRUE(test::make(learning("fuzzy-rl"))->learns());
  for (const char* id : {"fuzzy-rl", "fuzzy-rl-avoid", "fuzzy-rl-multi", "rl-fuzzified"})
    EXPECT_NO_THROW(test::make(id)) << id;
  EXPECT_THROW(test::make(nlohmann::json{{"id", "fuzzy-rl"}, {"params", {{"mode", "online"}}}}),
               input_error);
  EXPECT_THROW(
      test::make(nlohmann::json{{"id", "fuzzy-rl"}, {"params", {{"learner", {{"alpha", 0}}}}}}),
      input_error);
}

TEST(FuzzyRl, SteeringIsTheFiringWeightedAction) {
  auto c = test::make("fuzzy-rl");
  auto& frl = dynamic_cast<fuzzy_rl_controller&>(*c);
  c->reset({});
  // Untrained, every candidate ties; make one candidate per rule greedy: rule i picks i.
  rl::fuzzy_q_table& t = const_cast<rl::fuzzy_q_table&>(frl.learner().table());
  for (std::size_t i = 0; i < t.rules(); ++i)
    t.q(i, i) = 1.0;
  // 7.5 degrees: ZE (rule 3) and PS (rule 4) fire 0.5 each.
  const auto cmd = c->act(test::ball_at(7.5, 0.5));
  EXPECT_DOUBLE_EQ(cmd.steer_deg,
                   0.5 * frl.actions().steering(3) + 0.5 * frl.actions().steering(4));
  EXPECT_DOUBLE_EQ(cmd.speed_mps, 0.8);
}

TEST(FuzzyRl, DescribesTheStrongestRuleAndItsChosenAction) {
  auto c = test::make("fuzzy-rl");
  auto& frl = dynamic_cast<fuzzy_rl_controller&>(*c);
  c->reset({});
  EXPECT_EQ(c->describe_last_action(), "");
  rl::fuzzy_q_table& t = const_cast<rl::fuzzy_q_table&>(frl.learner().table());
  for (std::size_t i = 0; i < t.rules(); ++i)
    t.q(i, i) = 1.0;
  // 10 degrees: PS (rule 4) fires 2/3, ZE (rule 3) 1/3; rule 4 picks candidate 4.
  c->act(test::ball_at(10.0, 0.5));
  EXPECT_EQ(c->describe_last_action(), "rule " + frl.partition().rule_name(4) +
                                           " (phi 0.67) chose " + frl.actions().name(4) +
                                           "; 2 rules fire");
  c->act(test::ball_at(-90.0, 0.5));
  EXPECT_EQ(c->describe_last_action(), "rule " + frl.partition().rule_name(0) +
                                           " (phi 1.00) chose " + frl.actions().name(0) +
                                           "; 1 rule fires");
}

/// 600-step episodes on `random` starts, run seed 3, rewarded for pursuit: online learning.
struct pursuit_episodes {
  reward_ptr reward = reward_registry().create("pursuit", "reward");
  sim::world_def world;
  sim::scenario_ptr scenario = sim::scenario_registry().create("random", "scenario", world);

  void run(sim::controller& c, std::uint64_t episode) const {
    sim::episode_options opt;
    opt.steps = 600;
    sim::episode_runner runner(world, opt);
    sim::episode_hooks hooks;
    hooks.reward = reward.get();
    runner.run(*scenario, c, 3, episode, hooks);
  }
};

TEST(FuzzyRl, LearnsOnlineStateRoundTripsAndClonesAreIndependent) {
  auto c = test::make(learning("fuzzy-rl"));
  const auto before = c->to_json();
  const pursuit_episodes episodes;
  episodes.run(*c, 0);
  const auto after = c->to_json();
  EXPECT_NE(before.at("table"), after.at("table"));

  auto copy = test::make("fuzzy-rl");
  copy->from_json(after);
  EXPECT_EQ(copy->to_json().at("table"), after.at("table"));
  auto clone = c->clone();
  episodes.run(*c, 1);
  EXPECT_EQ(clone->to_json(), after);  // the clone did not see episode 1
  EXPECT_NE(c->to_json(), after);

  auto multi = test::make("fuzzy-rl-multi");
  try {
    multi->from_json(after);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("state.table.rules"), std::string::npos) << e.what();
  }
}

nlohmann::json per_output(const char* partition, const char* mode = "greedy") {
  return {{"id", "fuzzy-rl"},
          {"params",
           {{"partition", partition},
            {"consequents", "per_output"},
            {"mode", mode},
            {"learner", {{"alpha", 0.2}, {"policy", {{"schedule", {{"start", 0.2}}}}}}}}}};
}

TEST(FuzzyRl, PerOutputConsequentsHoldOneSteeringAndOneSpeedValueSetPerRule) {
  auto c = test::make(per_output("configs/fuzzy/rl-pursuit-speed.fll"));
  auto& frl = dynamic_cast<fuzzy_rl_controller&>(*c);
  ASSERT_NE(frl.speed_learner(), nullptr);
  EXPECT_EQ(frl.learner().actions(), frl.actions().steering_deg.size());
  EXPECT_EQ(frl.learner().outputs(), 1U);
  EXPECT_EQ(frl.speed_learner()->actions(), frl.actions().speed_mps.size());
  EXPECT_EQ(frl.speed_learner()->rules(), frl.learner().rules());
  // The joint form of the same file has steering x speed candidates per rule.
  auto joint = test::make(nlohmann::json{
      {"id", "fuzzy-rl"}, {"params", {{"partition", "configs/fuzzy/rl-pursuit-speed.fll"}}}});
  EXPECT_EQ(dynamic_cast<fuzzy_rl_controller&>(*joint).learner().actions(),
            frl.actions().steering_deg.size() * frl.actions().speed_mps.size());
  EXPECT_EQ(dynamic_cast<fuzzy_rl_controller&>(*joint).speed_learner(), nullptr);

  c->reset({});
  auto& steer_q = const_cast<rl::fuzzy_q_table&>(frl.learner().table());
  auto& speed_q = const_cast<rl::fuzzy_q_table&>(frl.speed_learner()->table());
  for (std::size_t i = 0; i < steer_q.rules(); ++i)
    steer_q.q(i, i) = 1.0;
  speed_q.q(3, 0) = 1.0;  // ZE crawls at the first speed, PS goes at the last
  speed_q.q(4, frl.actions().speed_mps.size() - 1) = 1.0;
  // 7.5 degrees: ZE (rule 3) and PS (rule 4) fire 0.5 each.
  const auto cmd = c->act(test::ball_at(7.5, 0.5));
  EXPECT_DOUBLE_EQ(cmd.steer_deg,
                   0.5 * frl.actions().steering(3) + 0.5 * frl.actions().steering(4));
  EXPECT_DOUBLE_EQ(cmd.speed_mps,
                   0.5 * frl.actions().speed_mps.front() + 0.5 * frl.actions().speed_mps.back());
  c->act(test::ball_at(10.0, 0.5));
  EXPECT_EQ(c->describe_last_action(), "rule " + frl.partition().rule_name(4) +
                                           " (phi 0.67) chose steering " +
                                           frl.actions().steering_names[4] + ", speed " +
                                           frl.actions().speed_names.back() + "; 2 rules fire");
}

TEST(FuzzyRl, PerOutputConsequentsLearnBothTablesAndRoundTripWhole) {
  auto c = test::make(per_output("configs/fuzzy/rl-pursuit-speed.fll", "learning"));
  const auto before = c->to_json();
  ASSERT_TRUE(before.contains("steering") && before.contains("speed"));
  const pursuit_episodes episodes;
  episodes.run(*c, 0);
  const auto after = c->to_json();
  EXPECT_NE(before.at("steering").at("table"), after.at("steering").at("table"));
  EXPECT_NE(before.at("speed").at("table"), after.at("speed").at("table"));

  auto copy = test::make(per_output("configs/fuzzy/rl-pursuit-speed.fll"));
  copy->from_json(after);
  EXPECT_EQ(copy->to_json().at("speed").at("table"), after.at("speed").at("table"));

  // A bad speed table is refused by name and leaves the steering table as it was.
  auto fresh = test::make(per_output("configs/fuzzy/rl-pursuit-speed.fll"));
  const auto untouched = fresh->to_json();
  nlohmann::json bad = after;
  bad["speed"] = before.at("steering");
  try {
    fresh->from_json(bad);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("state.speed"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fresh->to_json(), untouched);
  EXPECT_THROW(fresh->from_json(after.at("steering")), input_error);
  // A joint controller does not take a per-output state, and per_output needs speed actions.
  EXPECT_THROW(test::make("fuzzy-rl")->from_json(after), input_error);
  try {
    test::make(per_output("configs/fuzzy/rl-pursuit.fll"));
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("consequents"), std::string::npos) << e.what();
  }
}

TEST(RlFuzzified, QLearningOnTheWinningTermLearnsToTurnTowardsTheBall) {
  nlohmann::json j = read_json_file(test::source("configs/train/rl-fuzzified.json"));
  j["steps"] = 40000;
  j["epsilon"]["steps"] = 30000;
  const auto r = train(train_config::from_json(j), 2);
  const auto& q = r.model.at("state").at("q").at("values");
  ASSERT_EQ(q.size(), 7u);     // one state per ball angle term
  ASSERT_EQ(q[0].size(), 9u);  // nine steering angles
  auto c = r.controller->clone();
  c->reset({});
  EXPECT_GT(c->act(test::ball_at(120.0, 0.5)).steer_deg, 10.0);         // PL: turn left hard
  EXPECT_LT(c->act(test::ball_at(-120.0, 0.5)).steer_deg, -10.0);       // NL: turn right hard
  EXPECT_LE(std::abs(c->act(test::ball_at(2.0, 0.5)).steer_deg), 8.0);  // ZE: nearly straight
  // The command is one candidate, as the state is crisp.
  const double s = c->act(test::ball_at(50.0, 0.5)).steer_deg;
  const auto& a = dynamic_cast<const rl_fuzzified_controller&>(*c).actions().steering_deg;
  EXPECT_NE(std::find(a.begin(), a.end(), s), a.end());
}

}  // namespace
}  // namespace gnp::control

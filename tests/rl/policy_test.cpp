#include "rl/policy.hpp"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {
namespace {

using nlohmann::json;

TEST(Policy, GreedyBreaksTiesUniformlyAtRandom) {
  const std::array<double, 5> q = {1.0, 3.0, 2.0, 3.0, 3.0};
  rng r(11);
  std::array<int, 5> counts{};
  const int n = 30000;
  for (int i = 0; i < n; ++i)
    ++counts[greedy_action(q, r)];
  EXPECT_EQ(counts[0], 0);
  EXPECT_EQ(counts[2], 0);
  for (const std::size_t a : {1U, 3U, 4U})
    EXPECT_NEAR(counts[a] / double(n), 1.0 / 3.0, 0.015) << a;
}

TEST(Policy, GreedyWithoutTieDrawsNothing) {
  const std::array<double, 3> q = {0.0, 5.0, 1.0};
  rng r(3);
  const rng before = r;
  EXPECT_EQ(greedy_action(q, r), 1U);
  EXPECT_EQ(r, before);
  EXPECT_TRUE(is_greedy(q, 1));
  EXPECT_FALSE(is_greedy(q, 2));
}

TEST(Policy, SameSeedSameChoices) {
  const std::array<double, 4> q = {0.0, 0.0, 0.0, 0.0};
  rng a(99), b(99);
  for (int i = 0; i < 100; ++i)
    ASSERT_EQ(epsilon_greedy_action(q, 0.3, a), epsilon_greedy_action(q, 0.3, b));
}

TEST(Policy, EpsilonGreedyProbabilitiesAndFrequencies) {
  const std::array<double, 4> q = {1.0, 2.0, 2.0, 0.0};
  std::array<double, 4> p{};
  epsilon_greedy_probabilities(q, 0.2, p);
  EXPECT_DOUBLE_EQ(p[0], 0.05);
  EXPECT_DOUBLE_EQ(p[1], 0.05 + 0.4);
  EXPECT_DOUBLE_EQ(p[2], 0.05 + 0.4);
  EXPECT_DOUBLE_EQ(p[3], 0.05);
  EXPECT_DOUBLE_EQ(epsilon_greedy_expectation(q, 0.2), 0.2 * 1.25 + 0.8 * 2.0);
  rng r(5);
  std::array<int, 4> counts{};
  const int n = 40000;
  for (int i = 0; i < n; ++i)
    ++counts[epsilon_greedy_action(q, 0.2, r)];
  for (std::size_t a = 0; a < 4; ++a)
    EXPECT_NEAR(counts[a] / double(n), p[a], 0.01) << a;
}

TEST(Policy, SoftmaxProbabilitiesByHand) {
  const std::array<double, 3> q = {1.0, 2.0, 4.0};
  std::array<double, 3> p{};
  softmax_probabilities(q, 2.0, p);
  const double e0 = std::exp(-1.5), e1 = std::exp(-1.0), e2 = 1.0;
  const double z = e0 + e1 + e2;
  EXPECT_DOUBLE_EQ(p[0], e0 / z);
  EXPECT_DOUBLE_EQ(p[1], e1 / z);
  EXPECT_DOUBLE_EQ(p[2], e2 / z);
  EXPECT_DOUBLE_EQ(softmax_expectation(q, 2.0), (e0 * 1 + e1 * 2 + e2 * 4) / z);
  rng r(17);
  std::array<int, 3> counts{};
  const int n = 40000;
  for (int i = 0; i < n; ++i)
    ++counts[softmax_action(q, 2.0, r)];
  for (std::size_t a = 0; a < 3; ++a)
    EXPECT_NEAR(counts[a] / double(n), p[a], 0.01) << a;
}

TEST(Policy, SoftmaxTemperatureLimits) {
  const std::array<double, 3> q = {1.0, 2.0, 4.0};
  std::array<double, 3> p{};
  softmax_probabilities(q, 1e6, p);  // hot: near uniform
  for (const double v : p)
    EXPECT_NEAR(v, 1.0 / 3.0, 1e-5);
  softmax_probabilities(q, 0.0, p);  // zero: greedy
  EXPECT_EQ(p[2], 1.0);
  rng r(1);
  EXPECT_EQ(softmax_action(q, 0.0, r), 2U);
  EXPECT_EQ(softmax_expectation(q, 0.0), 4.0);
}

TEST(Policy, ScheduleAdvancesPerEpisodeOrPerStep) {
  const std::array<double, 2> q = {0.0, 1.0};
  rng r(2);
  policy per_episode(policy_kind::epsilon_greedy, epsilon_schedule::linear(0.5, 0.0, 5));
  EXPECT_EQ(per_episode.parameter(), 0.5);
  (void)per_episode.select(q, r);
  EXPECT_EQ(per_episode.parameter(), 0.5);
  EXPECT_EQ(per_episode.steps(), 1U);
  per_episode.end_episode();
  EXPECT_DOUBLE_EQ(per_episode.parameter(), 0.4);

  policy per_step(policy_kind::softmax, epsilon_schedule::exponential(1.0, 0.1, 0.5),
                  decay_unit::step);
  (void)per_step.select(q, r);
  (void)per_step.select(q, r);
  EXPECT_DOUBLE_EQ(per_step.parameter(), 0.25);
  per_step.end_episode();
  EXPECT_DOUBLE_EQ(per_step.parameter(), 0.25);

  // Epsilon 0 at the schedule's end: always greedy.
  policy done(policy_kind::epsilon_greedy, epsilon_schedule::linear(1.0, 0.0, 1));
  done.end_episode();
  for (int i = 0; i < 50; ++i)
    ASSERT_EQ(done.select(q, r), 1U);
}

TEST(Policy, ExpectationFollowsKind) {
  const std::array<double, 2> q = {0.0, 1.0};
  EXPECT_DOUBLE_EQ(policy::epsilon_greedy(0.5).expectation(q), 0.25 + 0.5);
  std::array<double, 2> p{};
  policy::softmax(1.0).probabilities(q, p);
  EXPECT_DOUBLE_EQ(policy::softmax(1.0).expectation(q), p[1]);
}

TEST(Policy, JsonRoundTripKeepsCounters) {
  policy p(policy_kind::softmax, epsilon_schedule::linear(2.0, 0.5, 10), decay_unit::episode);
  p.set_counters(7, 3);
  const json j = p;
  const policy back = json::parse(j.dump()).get<policy>();
  EXPECT_EQ(back, p);
  EXPECT_DOUBLE_EQ(back.parameter(), 2.0 - 1.5 * 0.3);
}

TEST(Policy, BadJsonNamesTheField) {
  auto where = [](const json& j) {
    try {
      (void)policy::parse(j, "learner.policy");
    } catch (const input_error& e) {
      return e.where();
    }
    return std::string("no error");
  };
  EXPECT_EQ(where(json::object()), "no error");
  EXPECT_EQ(where(json{{"kind", "greedy"}}), "learner.policy.kind");
  EXPECT_EQ(where(json{{"decay_per", "hour"}}), "learner.policy.decay_per");
  EXPECT_EQ(where(json{{"steps", -3}}), "learner.policy.steps");
  EXPECT_EQ(where(json{{"schedule", {{"start", 1.5}}}}), "learner.policy.schedule");
  EXPECT_EQ(where(json{{"schedule", {{"kind", 1}}}}), "learner.policy.schedule.kind");
  EXPECT_EQ(where(json{{"epsilon", 0.1}}), "learner.policy.epsilon");
}

}  // namespace
}  // namespace gnp::rl

#include "rl/td_control.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "rl/environments/cliff_walking.hpp"

namespace gnp::rl {
namespace {

TEST(ExpectedSarsa, UpdateByHandUsesThePolicyExpectation) {
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 1.0;
  p.policy = policy::epsilon_greedy(0.2);
  expected_sarsa l(2, 2, p);
  l.q()(1, 0) = 2.0;
  l.q()(1, 1) = 4.0;
  // E = 0.1 * 2 + 0.9 * 4 = 3.8 (epsilon/2 each, plus 1 - epsilon on the greedy one)
  l.update(0, 0, -1.0, 1, 0);  // 0 + 0.5 (-1 + 3.8) = 1.4
  EXPECT_DOUBLE_EQ(l.q()(0, 0), 1.4);

  p.policy = policy::softmax(1.0);
  expected_sarsa s(2, 2, p);
  s.q()(1, 0) = 2.0;
  s.q()(1, 1) = 4.0;
  const double w = std::exp(-2.0);
  s.update(0, 0, -1.0, 1);
  EXPECT_DOUBLE_EQ(s.q()(0, 0), 0.5 * (-1.0 + (w * 2 + 4) / (w + 1)));
}

// Figure 6.3's setting (cliff walking, epsilon 0.1, alpha 0.5): Expected Sarsa's online return
// is better than Sarsa's and Q-learning's, and its greedy path reaches the goal safely.
TEST(ExpectedSarsa, CliffWalkingBeatsSarsaAndQLearning) {
  const cliff_walking cliff;
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 1.0;
  p.policy = policy::epsilon_greedy(0.1);
  const int runs = 10;
  double es = 0, sa = 0, ql = 0;
  int safe = 0;
  for (std::uint64_t run = 0; run < runs; ++run) {
    rng r1 = rng::stream(63, {run, tag("es")});
    rng r2 = rng::stream(63, {run, tag("sarsa")});
    rng r3 = rng::stream(63, {run, tag("q")});
    expected_sarsa a(cliff.states(), cliff.actions(), p);
    sarsa b(cliff.states(), cliff.actions(), p);
    q_learning c(cliff.states(), cliff.actions(), p);
    for (int e = 0; e < 200; ++e) {
      es += run_episode(cliff, a, r1, 100000).return_ / (200.0 * runs);
      sa += run_episode(cliff, b, r2, 100000).return_ / (200.0 * runs);
      ql += run_episode(cliff, c, r3, 100000).return_ / (200.0 * runs);
    }
    const auto path = greedy_episode(cliff, a.q(), r1, 100);
    if (path.reached_terminal && path.return_ == -static_cast<double>(path.steps)) ++safe;
  }
  std::printf("cliff, first 200 episodes: Expected Sarsa %.2f, Sarsa %.2f, Q-learning %.2f\n", es,
              sa, ql);
  EXPECT_GT(es, sa);
  EXPECT_GT(es, ql);
  EXPECT_EQ(safe, runs);
}

}  // namespace
}  // namespace gnp::rl

#include "rl/td_control.hpp"

#include <gtest/gtest.h>

#include "rl/environments/cliff_walking.hpp"

namespace gnp::rl {
namespace {

TEST(QLearning, UpdateByHandUsesTheMaximum) {
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 0.9;
  q_learning l(2, 3, p);
  l.q()(1, 0) = 1.0;
  l.q()(1, 2) = 3.0;
  l.update(0, 1, 1.0, 1, 0);  // a' ignored: 0 + 0.5 (1 + 0.9 * 3 - 0) = 1.85
  EXPECT_DOUBLE_EQ(l.q()(0, 1), 1.85);
  l.update(0, 1, 1.0, 1);  // 1.85 + 0.5 (1 + 2.7 - 1.85) = 2.775
  EXPECT_DOUBLE_EQ(l.q()(0, 1), 2.775);
  l.update_terminal(1, 2, -1.0);  // 3 + 0.5 (-1 - 3) = 1
  EXPECT_EQ(l.q()(1, 2), 1.0);
}

// Example 6.6: Q-learning's greedy policy is the optimal 13-step path along the cliff edge.
TEST(QLearning, CliffWalkingGreedyPathIsTheOptimalEdge) {
  const cliff_walking cliff;
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 1.0;
  p.policy = policy::epsilon_greedy(0.1);
  for (std::uint64_t run = 0; run < 5; ++run) {
    rng r = rng::stream(66, {run, tag("cliff-q")});
    q_learning l(cliff.states(), cliff.actions(), p);
    for (int e = 0; e < 500; ++e)
      (void)run_episode(cliff, l, r, 100000);
    const auto path = greedy_episode(cliff, l.q(), r, 100);
    EXPECT_TRUE(path.reached_terminal) << run;
    EXPECT_EQ(path.steps, cliff_walking::optimal_steps) << run;
    EXPECT_EQ(path.return_, -13.0) << run;
    // Its values are the optimal ones: -13 from the start.
    EXPECT_NEAR(l.q().max(cliff.start()), -13.0, 1e-6) << run;
  }
}

TEST(QLearning, SameSeedSameTable) {
  const cliff_walking cliff;
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 1.0;
  q_learning a(cliff.states(), cliff.actions(), p), b(cliff.states(), cliff.actions(), p);
  rng ra(5), rb(5);
  for (int e = 0; e < 50; ++e) {
    (void)run_episode(cliff, a, ra, 100000);
    (void)run_episode(cliff, b, rb, 100000);
  }
  EXPECT_EQ(a.q(), b.q());
}

}  // namespace
}  // namespace gnp::rl

#include "rl/td_control.hpp"

#include <cstdio>

#include <gtest/gtest.h>

#include "rl/environments/cliff_walking.hpp"
#include "rl/environments/windy_gridworld.hpp"

namespace gnp::rl {
namespace {

learner_params textbook(double alpha, double epsilon) {
  learner_params p;
  p.alpha = alpha;
  p.gamma = 1.0;
  p.policy = policy::epsilon_greedy(epsilon);
  return p;
}

TEST(Sarsa, UpdateByHand) {
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 0.9;
  sarsa l(2, 2, p);
  l.q()(1, 0) = 2.0;
  l.q()(0, 1) = 1.0;
  l.update(0, 1, -1.0, 1, 0);  // 1 + 0.5 (-1 + 0.9 * 2 - 1) = 0.9
  EXPECT_DOUBLE_EQ(l.q()(0, 1), 0.9);
  l.update_terminal(1, 0, 4.0);  // 2 + 0.5 (4 - 2) = 3
  EXPECT_EQ(l.q()(1, 0), 3.0);
}

// Example 6.5 with the book's settings (epsilon 0.1, alpha 0.5): the episode count after 8,000
// time steps matches the book's figure (about 170; these seeds give 140-175).
//
// The greedy policy after exactly 8,000 steps is not reliably optimal with these settings:
// values of rarely taken actions are stale and, starting from 0, too high, so the greedy path
// often enters a self-loop (down against the wind) or a detour. Over 100 seeds it is the 15-step
// path in about 15% of runs; the book's "long since optimal" holds for its run, not in general.
TEST(Sarsa, WindyGridworldEpisodeCountMatchesTheBook) {
  const windy_gridworld world;
  double episodes = 0;
  for (std::uint64_t run = 0; run < 10; ++run) {
    rng r = rng::stream(65, {run, tag("windy")});
    sarsa l(world.states(), world.actions(), textbook(0.5, 0.1));
    std::size_t steps = 0;
    while (steps < 8000) {
      steps += run_episode(world, l, r, 8000 - steps).steps;
      episodes += 0.1;
    }
  }
  std::printf("windy, epsilon 0.1: %.1f episodes in 8000 steps (mean of 10 runs)\n", episodes);
  EXPECT_GT(episodes, 140.0);
  EXPECT_LT(episodes, 180.0);
}

// Example 6.5 with exploration that ends: epsilon falls linearly from 0.1 to 0 over the first
// 6,000 steps (per step), so the last 2,000 steps correct the stale values on the greedy path;
// the greedy path after 8,000 steps is then the optimal 15 steps.
TEST(Sarsa, WindyGridworldFindsOptimalPathWithin8000Steps) {
  const windy_gridworld world;
  int optimal = 0;
  for (std::uint64_t run = 0; run < 10; ++run) {
    rng r = rng::stream(65, {run, tag("windy")});
    learner_params p = textbook(0.5, 0.1);
    p.policy = policy(policy_kind::epsilon_greedy, epsilon_schedule::linear(0.1, 0.0, 6000),
                      decay_unit::step);
    sarsa l(world.states(), world.actions(), p);
    std::size_t steps = 0;
    // Exactly 8,000 time steps: the last episode may be cut short.
    while (steps < 8000)
      steps += run_episode(world, l, r, 8000 - steps).steps;
    const auto greedy = greedy_episode(world, l.q(), r, 100);
    if (greedy.reached_terminal && greedy.steps == windy_gridworld::optimal_steps) ++optimal;
  }
  std::printf("windy, epsilon 0.1 -> 0: greedy path optimal in %d/10 runs\n", optimal);
  EXPECT_GE(optimal, 9);
}

// Example 6.6 (Figure 6.4): with epsilon 0.1 Sarsa learns the safer path and earns a higher
// online return than Q-learning, which walks the cliff edge and falls off when it explores.
TEST(Sarsa, CliffWalkingOnlineReturnBeatsQLearning) {
  const cliff_walking cliff;
  const int runs = 10;
  double sarsa_return = 0, q_return = 0;
  int sarsa_safe = 0, sarsa_edge = 0;
  for (std::uint64_t run = 0; run < runs; ++run) {
    rng rs = rng::stream(66, {run, tag("cliff-sarsa")});
    rng rq = rng::stream(66, {run, tag("cliff-q")});
    sarsa s(cliff.states(), cliff.actions(), textbook(0.5, 0.1));
    q_learning q(cliff.states(), cliff.actions(), textbook(0.5, 0.1));
    for (int e = 0; e < 500; ++e) {
      const double gs = run_episode(cliff, s, rs, 100000).return_;
      const double gq = run_episode(cliff, q, rq, 100000).return_;
      if (e >= 400) {
        sarsa_return += gs / (100.0 * runs);
        q_return += gq / (100.0 * runs);
      }
    }
    const auto path = greedy_episode(cliff, s.q(), rs, 100);
    // Safer: reaches the goal without the cliff (every reward -1) on a longer path.
    if (path.reached_terminal && path.steps > cliff_walking::optimal_steps &&
        path.return_ == -static_cast<double>(path.steps))
      ++sarsa_safe;
    if (path.reached_terminal && path.steps == cliff_walking::optimal_steps) ++sarsa_edge;
  }
  std::printf("cliff, episodes 400-500: Sarsa %.2f, Q-learning %.2f; Sarsa safe in %d/%d\n",
              sarsa_return, q_return, sarsa_safe, runs);
  EXPECT_GT(sarsa_return, q_return);
  EXPECT_GT(sarsa_return, -40.0);
  EXPECT_LT(q_return, -40.0);
  // With alpha 0.5 some stale values leave Sarsa's greedy path looping in a few runs (about a
  // quarter over 100 seeds); where it reaches the goal it is a longer, safe path, never the edge.
  EXPECT_GE(sarsa_safe, 7);
  EXPECT_EQ(sarsa_edge, 0);
}

}  // namespace
}  // namespace gnp::rl

namespace gnp::rl {
namespace {

// Stability: a fixed seed gives these exact results. A change here changes every trained table,
// so it must be deliberate (values stored once from this implementation).
TEST(Sarsa, GoldenResultForAFixedSeed) {
  const cliff_walking cliff;
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 1.0;
  sarsa l(cliff.states(), cliff.actions(), p);
  rng r = rng::stream(2026, {tag("golden")});
  std::size_t steps = 0;
  for (int e = 0; e < 50; ++e)
    steps += run_episode(cliff, l, r, 100000).steps;
  double sum = 0;
  for (const double v : l.q().values())
    sum += v;
  EXPECT_EQ(steps, 2851U);
  EXPECT_EQ(sum, -0x1.261a020191ffep+11);
  EXPECT_EQ(l.q()(cliff.start(), move_up), -0x1.ebdaa69f9aafep+3);
  EXPECT_EQ(r.next(), 5466766272949954247ULL);
}

}  // namespace
}  // namespace gnp::rl

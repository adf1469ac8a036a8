#include "rl/td_control.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rl/environments/windy_gridworld.hpp"

namespace gnp::rl {
namespace {

learner_params make_sarsa_lambda(double alpha, double lambda, trace_kind kind) {
  learner_params p;
  p.alpha = alpha;
  p.gamma = 1.0;
  p.lambda = lambda;
  p.traces = kind;
  p.policy = policy::epsilon_greedy(0.1);
  return p;
}

// States 0 -> 1 -> 0 -> 2 -> terminal, action 0 throughout, reward 1 at the end, alpha 0.5,
// gamma 1, lambda 0.5. All errors are 0 until the last, so the final update shows the traces:
//   accumulating  e(0,0) = (0.25 + 1) * 0.5 = 0.625,  replacing  e(0,0) = 1 * 0.5 = 0.5,
//   e(1,0) = 1 * 0.5 * 0.5 = 0.25 either way, e(2,0) = 1.
TEST(SarsaLambda, AccumulatingAndReplacingTracesByHand) {
  for (const trace_kind kind : {trace_kind::accumulating, trace_kind::replacing}) {
    sarsa_lambda l(3, 2, make_sarsa_lambda(0.5, 0.5, kind));
    l.update(0, 0, 0.0, 1, 0);
    l.update(1, 0, 0.0, 0, 0);
    l.update(0, 0, 0.0, 2, 0);
    EXPECT_EQ(l.traces()[l.q().index(0, 0)], kind == trace_kind::accumulating ? 0.625 : 0.5);
    EXPECT_EQ(l.traces()[l.q().index(1, 0)], 0.25);
    l.update_terminal(2, 0, 1.0);
    EXPECT_EQ(l.q()(2, 0), 0.5);
    EXPECT_EQ(l.q()(1, 0), 0.125);
    EXPECT_EQ(l.q()(0, 0), kind == trace_kind::accumulating ? 0.3125 : 0.25);
    EXPECT_EQ(l.q()(0, 1), 0.0);
    EXPECT_EQ(l.traces().live(), 0U);
  }
}

TEST(SarsaLambda, EndEpisodeClearsTraces) {
  sarsa_lambda l(2, 2, make_sarsa_lambda(0.5, 0.9, trace_kind::accumulating));
  l.update(0, 0, 0.0, 1, 1);
  EXPECT_EQ(l.traces().live(), 1U);
  l.end_episode();
  EXPECT_EQ(l.traces().live(), 0U);
  EXPECT_EQ(l.policy().episodes(), 1U);
}

// Traces propagate the goal's news along the whole path: on the windy gridworld Sarsa(0.9)
// (lambda 0.5, alpha 0.5) finishes more episodes than one-step Sarsa in the first 2,000 steps.
TEST(SarsaLambda, TracesSpeedUpEarlyLearning) {
  const windy_gridworld world;
  for (const trace_kind kind : {trace_kind::accumulating, trace_kind::replacing}) {
    int with = 0, without = 0;
    for (std::uint64_t run = 0; run < 10; ++run) {
      rng r1 = rng::stream(12, {run, tag("lambda")});
      rng r2 = rng::stream(12, {run, tag("one-step")});
      sarsa_lambda a(world.states(), world.actions(), make_sarsa_lambda(0.5, 0.5, kind));
      sarsa b(world.states(), world.actions(), make_sarsa_lambda(0.5, 0.0, kind));
      for (std::size_t steps = 0; steps < 2000; ++with)
        steps += run_episode(world, a, r1, 2000 - steps).steps;
      for (std::size_t steps = 0; steps < 2000; ++without)
        steps += run_episode(world, b, r2, 2000 - steps).steps;
    }
    EXPECT_GT(with, without) << to_string(kind);
  }
}

TEST(SarsaLambda, LoadRebuildsTraces) {
  sarsa_lambda a(2, 2, make_sarsa_lambda(0.5, 0.9, trace_kind::replacing));
  a.update(0, 0, 1.0, 1, 1);
  sarsa_lambda b(2, 2, make_sarsa_lambda(0.1, 0.0, trace_kind::accumulating));
  b.load(a.save());
  EXPECT_EQ(b.q(), a.q());
  EXPECT_EQ(b.traces().kind(), trace_kind::replacing);
  EXPECT_EQ(b.traces().live(), 0U);
}

}  // namespace
}  // namespace gnp::rl

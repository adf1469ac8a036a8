#include "rl/td_control.hpp"

#include <gtest/gtest.h>

#include "rl/environments/cliff_walking.hpp"

namespace gnp::rl {
namespace {

learner_params make_q_lambda(double lambda, trace_kind kind = trace_kind::accumulating) {
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 1.0;
  p.lambda = lambda;
  p.traces = kind;
  p.policy = policy::epsilon_greedy(0.1);
  return p;
}

// 0 -(a0)-> 1 -(a1)-> 2, then A' = 0 in state 2 where action 1 is greedy: an exploratory
// action, so after the update every trace is cut and the next error no longer reaches (0, 0).
TEST(QLambda, WatkinsCutsTracesAfterAnExploratoryAction) {
  q_lambda l(3, 2, make_q_lambda(1.0));
  l.q()(1, 1) = 1.0;
  l.q()(2, 1) = 2.0;
  l.update(0, 0, 0.0, 1, 1);  // greedy A': delta = 1, Q(0,0) = 0.5, trace kept (gamma lambda = 1)
  EXPECT_EQ(l.q()(0, 0), 0.5);
  EXPECT_EQ(l.traces().live(), 1U);
  l.update(1, 1, 0.0, 2, 0);  // exploratory A': delta = 0 + 2 - 1 = 1, both traces used, then cut
  EXPECT_EQ(l.q()(0, 0), 1.0);
  EXPECT_EQ(l.q()(1, 1), 1.5);
  EXPECT_EQ(l.traces().live(), 0U);
  l.update(2, 0, 0.0, 0, 0);  // delta = 0 + max Q(0, .) - Q(2, 0) = 1; only (2, 0) is eligible
  EXPECT_EQ(l.q()(2, 0), 0.5);
  EXPECT_EQ(l.q()(0, 0), 1.0);
  EXPECT_EQ(l.q()(1, 1), 1.5);

  // Sarsa(lambda) in the same situation keeps its traces and changes (0, 0) again.
  sarsa_lambda s(3, 2, make_q_lambda(1.0));
  s.q()(1, 1) = 1.0;
  s.q()(2, 1) = 2.0;
  s.update(0, 0, 0.0, 1, 1);
  s.update(1, 1, 0.0, 2, 0);
  EXPECT_EQ(s.traces().live(), 2U);
}

TEST(QLambda, TiedNextActionCountsAsGreedy) {
  q_lambda l(2, 2, make_q_lambda(1.0));
  l.update(0, 0, 1.0, 1, 1);  // Q(1, .) all 0: A' = 1 ties for the maximum
  EXPECT_EQ(l.traces().live(), 1U);
}

TEST(QLambda, ReplacingVersusAccumulatingOnRevisit) {
  for (const trace_kind kind : {trace_kind::accumulating, trace_kind::replacing}) {
    learner_params p = make_q_lambda(0.5, kind);
    q_lambda l(2, 1, p);
    l.update(0, 0, 0.0, 1, 0);
    l.update(1, 0, 0.0, 0, 0);
    l.update(0, 0, 0.0, 1, 0);
    // e(0,0) = 0.25 + 1 (accumulating) or 1 (replacing), then decayed by 0.5.
    EXPECT_EQ(l.traces()[0], kind == trace_kind::accumulating ? 0.625 : 0.5);
  }
}

// Q(lambda) learns the greedy policy's values, so like Q-learning it finds the 13-step edge
// path. (With alpha 0.5 and lambda 0.5 it often settles on 15- or 17-step paths instead:
// the rarely explored pairs next to the edge keep too-low values; alpha 0.1 avoids that.)
TEST(QLambda, CliffWalkingLearnsTheOptimalPath) {
  const cliff_walking cliff;
  for (std::uint64_t run = 0; run < 5; ++run) {
    rng r = rng::stream(9, {run, tag("q-lambda")});
    learner_params p = make_q_lambda(0.5, trace_kind::replacing);
    p.alpha = 0.1;
    q_lambda l(cliff.states(), cliff.actions(), p);
    for (int e = 0; e < 500; ++e)
      (void)run_episode(cliff, l, r, 100000);
    const auto path = greedy_episode(cliff, l.q(), r, 100);
    EXPECT_TRUE(path.reached_terminal) << run;
    EXPECT_EQ(path.steps, cliff_walking::optimal_steps) << run;
  }
}

}  // namespace
}  // namespace gnp::rl

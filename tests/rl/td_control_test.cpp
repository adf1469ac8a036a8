#include "rl/td_control.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "rl/environments/cliff_walking.hpp"
#include "rl/environments/environment.hpp"

namespace gnp::rl {
namespace {

learner_params traced(double lambda, trace_kind kind = trace_kind::accumulating) {
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 0.9;
  p.lambda = lambda;
  p.traces = kind;
  p.policy = policy::epsilon_greedy(0.1);
  return p;
}

template <class A, class B>
void expect_same_learning_on_the_cliff(A a, B b) {
  const cliff_walking cliff;
  rng ra(11), rb(11);
  for (int e = 0; e < 60; ++e) {
    (void)run_episode(cliff, a, ra, 100000);
    (void)run_episode(cliff, b, rb, 100000);
  }
  EXPECT_EQ(a.q(), b.q());
}

TEST(TdControl, EveryLambdaFormAtZeroIsItsOneStepMethod) {
  const cliff_walking cliff;
  const std::size_t n = cliff.states(), m = cliff.actions();
  expect_same_learning_on_the_cliff(sarsa_lambda(n, m, traced(0.0)), sarsa(n, m, traced(0.0)));
  expect_same_learning_on_the_cliff(q_lambda(n, m, traced(0.0)), q_learning(n, m, traced(0.0)));
  expect_same_learning_on_the_cliff(expected_sarsa_lambda(n, m, traced(0.0)),
                                    expected_sarsa(n, m, traced(0.0)));
}

TEST(TdControl, ExpectedSarsaLambdaSpreadsTheErrorByHand) {
  learner_params p = traced(0.5);
  p.gamma = 1.0;
  p.policy = policy::epsilon_greedy(0.0);  // the expectation is the max
  expected_sarsa_lambda l(3, 1, p);
  l.update(0, 0, 0.0, 1, 0);  // delta 0; e(0) = 1, then 0.5
  l.update(1, 0, 2.0, 2, 0);  // delta 2: Q(1) += 0.5 * 2 * 1, Q(0) += 0.5 * 2 * 0.5
  EXPECT_DOUBLE_EQ(l.q()(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(l.q()(0, 0), 0.5);
  EXPECT_EQ(l.traces().live(), 2U);
  l.update_terminal(2, 0, 1.0);  // delta 1 through e(2) = 1, e(1) = 0.5, e(0) = 0.25; cleared
  EXPECT_DOUBLE_EQ(l.q()(2, 0), 0.5);
  EXPECT_DOUBLE_EQ(l.q()(1, 0), 1.25);
  EXPECT_DOUBLE_EQ(l.q()(0, 0), 0.625);
  EXPECT_EQ(l.traces().live(), 0U);
}

TEST(TdControl, FlatUpdateMatchesTheTabularLearners) {
  // The same transitions through td_update on a plain vector and through sarsa_lambda.
  const learner_params p = traced(0.8, trace_kind::replacing);
  sarsa_lambda table(4, 1, p);
  std::vector<double> flat(4, 0.0);
  td_update td(flat.size(), p, trace_rule::decaying);
  const std::size_t path[] = {0, 1, 2, 1, 3, 0, 2};
  const double rewards[] = {0.5, -1.0, 2.0, 0.0, 1.5, -0.5};
  for (std::size_t k = 0; k + 1 < std::size(path); ++k) {
    table.update(path[k], 0, rewards[k], path[k + 1], 0);
    td.step(flat, path[k], rewards[k], flat[path[k + 1]], p);
  }
  for (std::size_t s = 0; s < flat.size(); ++s)
    EXPECT_EQ(flat[s], table.q()(s, 0)) << "state " << s;
}

TEST(TdControl, WatkinsCutsTracesAfterAnExploratoryActionOnly) {
  const learner_params p = traced(1.0);
  td_update td(4, p, trace_rule::watkins);
  std::vector<double> v(4, 0.0);
  td.step(v, 0, 1.0, 0.0, p, true);
  EXPECT_EQ(td.traces().live(), 1U);
  td.step(v, 1, 1.0, 0.0, p, false);  // exploratory next action: applied, then cut
  EXPECT_EQ(td.traces().live(), 0U);
  EXPECT_GT(v[0], 0.5);  // the cut step still reached the earlier trace
  td_update none(4, p, trace_rule::none);
  EXPECT_EQ(none.traces().size(), 0U);  // one-step methods keep no traces
}

}  // namespace
}  // namespace gnp::rl

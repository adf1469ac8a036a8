#include "rl/tabular_learner.hpp"

#include <array>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "rl/fuzzy_q_learning.hpp"
#include "rl/td_control.hpp"
#include "tests/allocation_counter.hpp"

GNP_DEFINE_ALLOCATION_COUNTER()

namespace gnp::rl {
namespace {

using nlohmann::json;

TEST(TabularLearner, SaveLoadRoundTripRestoresBehaviour) {
  learner_params p;
  p.alpha = 0.5;
  p.policy = policy::epsilon_greedy(0.3);
  q_learning a(4, 3, p);
  rng r(1);
  for (int i = 0; i < 200; ++i) {
    const std::size_t s = r.below(4), act = a.select_action(s, r);
    a.update(s, act, r.uniform(-1, 1), r.below(4));
  }
  q_learning b(4, 3, learner_params{});
  b.load(json::parse(a.save().dump()));
  EXPECT_EQ(b.q(), a.q());
  EXPECT_EQ(b.params(), a.params());
  rng ra(7), rb(7);
  for (std::size_t s = 0; s < 4; ++s)
    EXPECT_EQ(a.select_action(s, ra), b.select_action(s, rb));
}

TEST(TabularLearner, LoadRefusesWrongShapeAndLeavesLearnerUntouched) {
  q_learning a(4, 3, learner_params{});
  a.q()(0, 0) = 1.0;
  const q_learning other(5, 3, learner_params{});
  try {
    a.load(other.save(), "nodes[2]");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "nodes[2].q.states: expected 4, got 5");
  }
  json bad = a.save();
  bad["q"]["values"][3][1] = true;
  bad["q"]["values"][0][0] = 9.0;
  EXPECT_THROW(a.load(bad), input_error);
  EXPECT_EQ(a.q()(0, 0), 1.0);
  bad = a.save();
  bad["params"]["alpha"] = 2;
  try {
    a.load(bad, "x");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "x.params.alpha");
  }
}

TEST(TabularLearner, ConstructorValidatesAndInitialises) {
  learner_params p;
  p.initial_q = -2.0;
  const sarsa_lambda l(2, 2, p);
  EXPECT_EQ(l.q()(1, 1), -2.0);
  p.gamma = -0.1;
  EXPECT_THROW(q_learning(2, 2, p), input_error);
}

template <class Learner>
std::size_t allocations_in_steps(Learner& l, rng& r) {
  const std::size_t before = gnp::test_support::allocations().load();
  std::size_t s = 0, a = l.select_action(s, r);
  for (int i = 0; i < 1000; ++i) {
    const std::size_t s2 = r.below(6);
    const std::size_t a2 = l.select_action(s2, r);
    if (i % 50 == 49) {
      l.update_terminal(s, a, -1.0);
      l.end_episode();
    } else {
      l.update(s, a, r.uniform(), s2, a2);
    }
    s = s2;
    a = a2;
  }
  return gnp::test_support::allocations().load() - before;
}

TEST(TabularLearner, PerStepCallsDoNotAllocate) {
  if (!gnp::test_support::allocation_counting)
    GTEST_SKIP()
        << "allocations are not counted under the sanitizers (tests/allocation_counter.hpp)";
  learner_params p;
  p.lambda = 0.9;
  rng r(3);
  sarsa a(6, 4, p);
  q_learning b(6, 4, p);
  expected_sarsa c(6, 4, p);
  sarsa_lambda d(6, 4, p);
  q_lambda e(6, 4, p);
  p.policy = policy::softmax(0.5);
  sarsa f(6, 4, p);
  EXPECT_EQ(allocations_in_steps(a, r), 0U);
  EXPECT_EQ(allocations_in_steps(b, r), 0U);
  EXPECT_EQ(allocations_in_steps(c, r), 0U);
  EXPECT_EQ(allocations_in_steps(d, r), 0U);
  EXPECT_EQ(allocations_in_steps(e, r), 0U);
  EXPECT_EQ(allocations_in_steps(f, r), 0U);
  // Copies (clones of a learning controller or GNP program) learn without allocating either,
  // however many traces were live when they were made.
  sarsa_lambda d_copy = d;
  q_lambda e_copy(e);
  EXPECT_EQ(allocations_in_steps(d_copy, r), 0U);
  EXPECT_EQ(allocations_in_steps(e_copy, r), 0U);

  fuzzy_q_learning fql(3, {-1.0, 0.0, 1.0}, p);
  std::array<double, 3> w = {0.2, 0.5, 0.3};
  const std::size_t before = gnp::test_support::allocations().load();
  for (int i = 0; i < 1000; ++i) {
    (void)fql.select(w, r);
    w = {r.uniform(), r.uniform(), 0.1};
    fql.update(r.uniform(), w);
  }
  EXPECT_EQ(gnp::test_support::allocations().load() - before, 0U);
  // The counter itself works.
  const std::size_t probe = gnp::test_support::allocations().load();
  static int* volatile escaped = nullptr;  // keeps the pair from being elided
  escaped = new int(1);
  delete escaped;
  EXPECT_EQ(gnp::test_support::allocations().load() - probe, 1U);
}

}  // namespace
}  // namespace gnp::rl

#include "rl/tabular_learner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "rl/q_learning.hpp"
#include "rl/sarsa_lambda.hpp"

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

}  // namespace
}  // namespace gnp::rl

#include "rl/fuzzy_q_learning.hpp"

#include <array>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {
namespace {

using nlohmann::json;

// Three rules, candidates {-1, 0, 1}, alpha 0.5, gamma 0.9, greedy (epsilon 0) so the choices
// are the rows' maxima:
//   q = [[0.2, 0.5, -0.1],     rule 0 picks candidate 1 (0)
//        [1.0, 0.0,  0.3],     rule 1 picks candidate 0 (-1)
//        [0.0, 0.4,  0.1]]     rule 2 picks candidate 1 (0)
fuzzy_q_learning make(double lambda) {
  learner_params p;
  p.alpha = 0.5;
  p.gamma = 0.9;
  p.lambda = lambda;
  p.policy = policy::epsilon_greedy(0.0);
  fuzzy_q_learning f(3, {-1.0, 0.0, 1.0}, p);
  const double q[3][3] = {{0.2, 0.5, -0.1}, {1.0, 0.0, 0.3}, {0.0, 0.4, 0.1}};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      f.table().q(i, j) = q[i][j];
  return f;
}

TEST(FuzzyQLearning, OneStepUpdateByHand) {
  fuzzy_q_learning f = make(0.0);
  rng r(1);
  // Raw strengths 0.5, 1.5, 0 normalise to 0.25, 0.75, 0.
  const std::array<double, 3> w = {0.5, 1.5, 0.0};
  const auto u = f.select(w, r);
  ASSERT_EQ(u.size(), 1U);
  EXPECT_EQ(f.firing()[0], 0.25);
  EXPECT_EQ(f.firing()[1], 0.75);
  EXPECT_EQ(f.chosen()[0], 1U);
  EXPECT_EQ(f.chosen()[1], 0U);
  EXPECT_DOUBLE_EQ(u[0], 0.25 * 0.0 + 0.75 * -1.0);        // U(x) = -0.75
  EXPECT_DOUBLE_EQ(f.q_value(), 0.25 * 0.5 + 0.75 * 1.0);  // Q(x, U) = 0.875

  // x' fires rules 1 and 2 equally: V(x') = 0.5 * 1.0 + 0.5 * 0.4 = 0.7.
  const std::array<double, 3> w2 = {0.0, 3.0, 3.0};
  f.update(1.0, w2);
  const double delta = 1.0 + 0.9 * 0.7 - 0.875;  // 0.755
  EXPECT_DOUBLE_EQ(f.td_error(), delta);
  EXPECT_DOUBLE_EQ(f.table().q(0, 1), 0.5 + 0.5 * delta * 0.25);  // 0.594375
  EXPECT_DOUBLE_EQ(f.table().q(1, 0), 1.0 + 0.5 * delta * 0.75);  // 1.283125
  EXPECT_DOUBLE_EQ(f.table().q(0, 1), 0.594375);
  EXPECT_DOUBLE_EQ(f.table().q(1, 0), 1.283125);
  // Nothing else moves.
  EXPECT_EQ(f.table().q(0, 0), 0.2);
  EXPECT_EQ(f.table().q(1, 2), 0.3);
  EXPECT_EQ(f.table().q(2, 1), 0.4);
  EXPECT_EQ(f.traces().live(), 0U);
}

TEST(FuzzyQLearning, EligibilityTracesByHand) {
  fuzzy_q_learning f = make(0.5);  // gamma lambda = 0.45
  rng r(2);
  const std::array<double, 3> w = {0.5, 1.5, 0.0};
  const std::array<double, 3> w2 = {0.0, 0.5, 0.5};
  (void)f.select(w, r);
  f.update(1.0, w2);  // the first step is the one-step update
  EXPECT_DOUBLE_EQ(f.table().q(1, 0), 1.283125);
  EXPECT_DOUBLE_EQ(f.traces()[f.table().q.index(0, 1)], 0.25 * 0.45);
  EXPECT_DOUBLE_EQ(f.traces()[f.table().q.index(1, 0)], 0.75 * 0.45);

  // Second step in x': rule 1 picks candidate 0 (1.283125), rule 2 candidate 1 (0.4).
  const auto u = f.select(w2, r);
  EXPECT_DOUBLE_EQ(u[0], 0.5 * -1.0 + 0.5 * 0.0);
  const double q = 0.5 * 1.283125 + 0.5 * 0.4;  // 0.8415625
  EXPECT_DOUBLE_EQ(f.q_value(), q);
  f.update_terminal(-1.0);
  const double delta = -1.0 - q;
  const double step = 0.5 * delta;
  EXPECT_DOUBLE_EQ(f.table().q(0, 1), 0.594375 + step * 0.1125);
  EXPECT_DOUBLE_EQ(f.table().q(1, 0), 1.283125 + step * (0.3375 + 0.5));
  EXPECT_DOUBLE_EQ(f.table().q(2, 1), 0.4 + step * 0.5);
  EXPECT_EQ(f.traces().live(), 0U);
}

TEST(FuzzyQLearning, ExplorationPerRuleIsSeeded) {
  learner_params p;
  p.policy = policy::epsilon_greedy(0.5);
  fuzzy_q_learning a(4, {0.0, 1.0, 2.0}, p), b(4, {0.0, 1.0, 2.0}, p);
  rng ra(21), rb(21);
  const std::array<double, 4> w = {1.0, 1.0, 1.0, 1.0};
  std::array<int, 3> counts{};
  for (int i = 0; i < 300; ++i) {
    const double ua = a.select(w, ra)[0];
    ASSERT_EQ(ua, b.select(w, rb)[0]);
    ++counts[a.chosen()[0]];
    a.update(0.0, w);
    b.update(0.0, w);
  }
  // All q-values stay 0, so every candidate is chosen: ties are broken at random.
  for (const int c : counts)
    EXPECT_GT(c, 60);
  EXPECT_EQ(a.policy().steps(), 300U);
}

TEST(FuzzyQLearning, GreedyEvaluationAndMultiDimensionalActions) {
  learner_params p;
  // Two rules, two candidates of (speed, steering).
  fuzzy_q_learning f(2, 2, 2, {0.1, -30.0, 0.5, 0.0, 0.2, 30.0, 1.0, 0.0}, p);
  f.table().q(0, 1) = 1.0;  // rule 0 prefers (0.5, 0)
  f.table().q(1, 0) = 1.0;  // rule 1 prefers (0.2, 30)
  rng r(4);
  const std::array<double, 2> w = {0.5, 1.5};
  const auto u = f.greedy(w, r);
  ASSERT_EQ(u.size(), 2U);
  EXPECT_DOUBLE_EQ(u[0], 0.25 * 0.5 + 0.75 * 0.2);
  EXPECT_DOUBLE_EQ(u[1], 0.25 * 0.0 + 0.75 * 30.0);
  EXPECT_THROW(f.update(0.0, w), std::logic_error);  // greedy does not record a step
  EXPECT_DOUBLE_EQ(f.value(w), 1.0);
}

TEST(FuzzyQLearning, SparseFormsGiveTheBitsOfTheDenseOnes) {
  learner_params p;
  p.alpha = 0.3;
  p.gamma = 0.9;
  p.lambda = 0.7;
  p.policy = policy::epsilon_greedy(0.4);
  fuzzy_q_learning dense(6, {-1.0, 0.0, 1.0}, p);
  fuzzy_q_learning sparse = dense;
  rng rd = rng::stream(5, {}), rs = rng::stream(5, {});
  auto draw = [](std::uint64_t step, std::vector<double>& w, std::vector<std::size_t>& active) {
    w.assign(6, 0.0);
    active.clear();
    const std::size_t first = step % 5;  // two neighbouring rules fire
    w[first] = 0.25 + 0.1 * static_cast<double>(step % 3);
    w[first + 1] = 1.0 - w[first];
    active = {first, first + 1};
  };
  std::vector<double> w, w2;
  std::vector<std::size_t> a, a2;
  draw(0, w, a);
  for (std::uint64_t step = 0; step < 200; ++step) {
    const auto ud = dense.select(w, rd);
    const double dense_u = ud[0];
    const auto us = sparse.select(w, a, rs);
    EXPECT_EQ(dense_u, us[0]) << step;
    draw(step + 1, w2, a2);
    const double r = static_cast<double>(step % 7) - 3.0;
    dense.update(r, w2);
    sparse.update(r, w2, a2);
    EXPECT_EQ(dense.td_error(), sparse.td_error()) << step;
    std::swap(w, w2);
    std::swap(a, a2);
  }
  EXPECT_EQ(dense.table(), sparse.table());
  const auto gd = dense.greedy(w, rd);
  const double greedy_dense = gd[0];
  EXPECT_EQ(greedy_dense, sparse.greedy(w, a, rs)[0]);
  EXPECT_EQ(dense.chosen()[a[0]], sparse.chosen()[a[0]]);
  EXPECT_EQ(std::vector<double>(dense.firing().begin(), dense.firing().end()),
            std::vector<double>(sparse.firing().begin(), sparse.firing().end()));
}

TEST(FuzzyQLearning, RejectsBadFiringStrengths) {
  fuzzy_q_learning f = make(0.0);
  rng r(1);
  EXPECT_THROW(f.select(std::array<double, 3>{0, 0, 0}, r), std::invalid_argument);
  EXPECT_THROW(f.select(std::array<double, 3>{0.5, -0.1, 0}, r), std::invalid_argument);
  EXPECT_THROW(f.select(std::array<double, 2>{0.5, 0.5}, r), std::invalid_argument);
}

TEST(FuzzyQLearning, TableJsonRoundTripAndValidation) {
  fuzzy_q_learning f = make(0.0);
  const json j = f.table();
  EXPECT_EQ(j["action_values"][0][2], 1.0);
  EXPECT_EQ(json::parse(j.dump()).get<fuzzy_q_table>(), f.table());

  fuzzy_q_learning g(2, 2, 2, {1, 2, 3, 4, 5, 6, 7, 8}, learner_params{});
  const json jg = g.table();
  EXPECT_EQ(jg["action_values"][1][0], json::array({5.0, 6.0}));
  EXPECT_EQ(json::parse(jg.dump()).get<fuzzy_q_table>(), g.table());

  auto where = [](const json& bad) {
    try {
      (void)fuzzy_q_table::parse(bad, "agent.table");
    } catch (const input_error& e) {
      return e.where();
    }
    return std::string("no error");
  };
  json bad = jg;
  bad["action_values"][1][0] = json::array({5.0});
  EXPECT_EQ(where(bad), "agent.table.action_values[1][0]");
  bad = jg;
  bad["q"][0][1] = "high";
  EXPECT_EQ(where(bad), "agent.table.q[0][1]");
  bad = jg;
  bad.erase("outputs");
  EXPECT_EQ(where(bad), "agent.table.outputs");

  // Learner save/load: same shapes only.
  fuzzy_q_learning h = make(0.0);
  h.table().q(2, 2) = 9.0;
  f.load(json::parse(h.save().dump()));
  EXPECT_EQ(f.table(), h.table());
  try {
    f.load(g.save(), "nodes[1]");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "nodes[1].table.rules: expected 3, got 2");
  }
}

}  // namespace
}  // namespace gnp::rl

#include "rl/td_prediction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "rl/environments/random_walk.hpp"
#include "rl/monte_carlo_prediction.hpp"

namespace gnp::rl {
namespace {

// One random-walk episode (Example 6.2) fed to a TD learner.
template <class Td>
void td_episode(const random_walk& walk, Td& td, rng& r) {
  std::size_t s = walk.start();
  for (;;) {
    const step_result out = walk.step(s, r);
    if (out.terminal) {
      td.update_terminal(s, out.reward);
      return;
    }
    td.update(s, out.reward, out.state);
    s = out.state;
  }
}

void mc_episode(const random_walk& walk, monte_carlo_prediction& mc, rng& r) {
  std::size_t s = walk.start();
  for (;;) {
    const step_result out = walk.step(s, r);
    mc.record(s, out.reward);
    if (out.terminal) break;
    s = out.state;
  }
  mc.end_episode();
}

TEST(Td0, UpdateByHand) {
  td0 td(3, 0.5, 0.9, 1.0);
  td.update(0, 2.0, 1);  // 1 + 0.5 (2 + 0.9 - 1) = 1.95
  EXPECT_DOUBLE_EQ(td.values()[0], 1.95);
  td.update_terminal(1, -1.0);  // 1 + 0.5 (-1 - 1) = 0
  EXPECT_EQ(td.values()[1], 0.0);
  auto avg = td0::sample_average(2, 1.0);
  avg.update_terminal(0, 4.0);  // n = 1: V = 4
  avg.update_terminal(0, 2.0);  // n = 2: V = 4 + (2 - 4) / 2 = 3
  EXPECT_EQ(avg.values()[0], 3.0);
  EXPECT_EQ(avg.visits(0), 2U);
  EXPECT_THROW(td0(2, 1.5, 1.0), input_error);
}

// Example 6.2: TD(0) with a 1/n step size finds the true values 1/6..5/6.
TEST(Td0, RandomWalkSampleAverageConvergesToTrueValues) {
  const random_walk walk;
  const auto truth = walk.true_values();
  const int runs = 20;
  std::vector<double> mean(5, 0.0);
  double max_error = 0;
  for (int run = 0; run < runs; ++run) {
    rng r = rng::stream(2026, {static_cast<std::uint64_t>(run), tag("td0-1/n")});
    auto td = td0::sample_average(5, 1.0, 0.5);
    for (int e = 0; e < 20000; ++e)
      td_episode(walk, td, r);
    double worst = 0;
    for (std::size_t s = 0; s < 5; ++s)
      worst = std::max(worst, std::abs(td.values()[s] - truth[s]));
    max_error = std::max(max_error, worst);
    for (std::size_t s = 0; s < 5; ++s) {
      // 1/n steps converge slowly here (the error decays like a small power of n), so single
      // runs stay a few hundredths off; their mean is within 0.01.
      EXPECT_NEAR(td.values()[s], truth[s], 0.08) << "run " << run << " state " << s;
      mean[s] += td.values()[s] / runs;
    }
  }
  double mean_error = 0;
  for (std::size_t s = 0; s < 5; ++s) {
    mean_error = std::max(mean_error, std::abs(mean[s] - truth[s]));
    EXPECT_NEAR(mean[s], truth[s], 0.01) << "state " << s;
  }
  std::printf("TD(0) 1/n, 20000 episodes: mean of %d runs within %.4f, worst run %.4f\n", runs,
              mean_error, max_error);
}

// Figure 6.2 (right): after 100 episodes, averaged over 100 runs, TD(0) has a lower RMS error
// than constant-alpha Monte Carlo at the same alpha; V starts at 0.5.
TEST(Td0, RandomWalkBeatsConstantAlphaMonteCarlo) {
  const random_walk walk;
  const auto truth = walk.true_values();
  for (const double alpha : {0.05, 0.1}) {
    double td_rms = 0, mc_rms = 0, first_rms = 0;
    for (std::uint64_t run = 0; run < 100; ++run) {
      rng r = rng::stream(7, {run, tag("td-vs-mc")});
      td0 td(5, alpha, 1.0, 0.5);
      monte_carlo_prediction mc(5, alpha, 1.0, 0.5, mc_visits::every);
      monte_carlo_prediction first(5, alpha, 1.0, 0.5, mc_visits::first);
      for (int e = 0; e < 100; ++e) {
        td_episode(walk, td, r);
        mc_episode(walk, mc, r);
        mc_episode(walk, first, r);
      }
      td_rms += rms_error(td.values(), truth) / 100;
      mc_rms += rms_error(mc.values(), truth) / 100;
      first_rms += rms_error(first.values(), truth) / 100;
    }
    RecordProperty(
        "alpha_" + std::to_string(alpha),
        std::to_string(td_rms) + " " + std::to_string(mc_rms) + " " + std::to_string(first_rms));
    std::printf("alpha %.2f: RMS TD %.4f, MC every-visit %.4f, MC first-visit %.4f\n", alpha,
                td_rms, mc_rms, first_rms);
    EXPECT_LT(td_rms, mc_rms) << "alpha " << alpha;
    EXPECT_LT(td_rms, first_rms) << "alpha " << alpha;
  }
}

TEST(TdLambda, LambdaZeroIsTd0) {
  const random_walk walk;
  td0 a(5, 0.1, 1.0, 0.5);
  td_lambda b(5, 0.1, 1.0, 0.0, trace_kind::accumulating, 0.5);
  rng ra(4), rb(4);
  for (int e = 0; e < 50; ++e) {
    td_episode(walk, a, ra);
    td_episode(walk, b, rb);
  }
  EXPECT_EQ(a.values(), b.values());
}

TEST(TdLambda, TracesSpreadTheErrorBackwards) {
  // 0 -> 1 -> terminal with reward 1, alpha 1, gamma 1, lambda 0.5, V = 0: the final error 1
  // reaches state 0 through its trace 0.5.
  td_lambda td(2, 1.0, 1.0, 0.5);
  td.update(0, 0.0, 1);
  EXPECT_EQ(td.traces()[0], 0.5);
  td.update_terminal(1, 1.0);
  EXPECT_EQ(td.values()[1], 1.0);
  EXPECT_EQ(td.values()[0], 0.5);
  EXPECT_EQ(td.traces().live(), 0U);

  td_lambda rep(1, 0.5, 1.0, 1.0, trace_kind::replacing);
  rep.update(0, 0.0, 0);
  rep.update(0, 0.0, 0);
  EXPECT_EQ(rep.traces()[0], 1.0);  // accumulating would give 2
}

TEST(TdLambda, RandomWalkConverges) {
  const random_walk walk;
  const auto truth = walk.true_values();
  for (const trace_kind kind : {trace_kind::accumulating, trace_kind::replacing}) {
    double rms = 0;
    for (std::uint64_t run = 0; run < 10; ++run) {
      rng r = rng::stream(11, {run, tag("td-lambda")});
      td_lambda td(5, 0.01, 1.0, 0.5, kind, 0.5);
      for (int e = 0; e < 2000; ++e)
        td_episode(walk, td, r);
      rms += rms_error(td.values(), truth) / 10;
    }
    std::printf("TD(0.5) %s: RMS %.4f\n", to_string(kind).c_str(), rms);
    EXPECT_LT(rms, 0.03) << to_string(kind);
  }
}

}  // namespace
}  // namespace gnp::rl

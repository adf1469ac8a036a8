#include "rl/monte_carlo_prediction.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp::rl {
namespace {

// Episode 0 -> 1 -> 0 -> terminal with rewards 1, 0, 2 and gamma 0.5:
// returns G_2 = 2, G_1 = 0 + 0.5 * 2 = 1, G_0 = 1 + 0.5 * 1 = 1.5.
TEST(MonteCarloPrediction, EveryVisitUpdatesBackwardsByHand) {
  monte_carlo_prediction mc(2, 0.5, 0.5, 0.0, mc_visits::every);
  mc.record(0, 1.0);
  mc.record(1, 0.0);
  mc.record(0, 2.0);
  mc.end_episode();
  // t = 2: V0 = 0 + 0.5 (2 - 0) = 1;  t = 1: V1 = 0.5;  t = 0: V0 = 1 + 0.5 (1.5 - 1) = 1.25
  EXPECT_EQ(mc.values()[0], 1.25);
  EXPECT_EQ(mc.values()[1], 0.5);
}

TEST(MonteCarloPrediction, FirstVisitUsesOnlyTheFirstOccurrence) {
  monte_carlo_prediction mc(2, 0.5, 0.5, 0.0, mc_visits::first);
  mc.record(0, 1.0);
  mc.record(1, 0.0);
  mc.record(0, 2.0);
  mc.end_episode();
  EXPECT_EQ(mc.values()[0], 0.75);
  EXPECT_EQ(mc.values()[1], 0.5);
  // The next episode starts from scratch.
  mc.record(1, 1.0);
  mc.end_episode();
  EXPECT_EQ(mc.values()[1], 0.75);
}

TEST(MonteCarloPrediction, ValidatesParameters) {
  EXPECT_THROW(monte_carlo_prediction(2, 0.0, 1.0), input_error);
  EXPECT_THROW(monte_carlo_prediction(2, 0.1, 2.0), input_error);
}

}  // namespace
}  // namespace gnp::rl

#include "rl/environments/random_walk.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace gnp::rl {
namespace {

TEST(RandomWalk, LayoutAndTrueValues) {
  const random_walk walk;
  EXPECT_EQ(walk.states(), 5U);
  EXPECT_EQ(walk.start(), 2U);  // C
  const auto v = walk.true_values();
  ASSERT_EQ(v.size(), 5U);
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_DOUBLE_EQ(v[i], (i + 1) / 6.0);
  EXPECT_THROW(random_walk(4), std::invalid_argument);
  EXPECT_EQ(random_walk(19).start(), 9U);
}

TEST(RandomWalk, StepsAreFairAndEndsReward) {
  const random_walk walk;
  rng r(8);
  int left = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto out = walk.step(2, r);
    ASSERT_FALSE(out.terminal);
    ASSERT_EQ(out.reward, 0.0);
    ASSERT_TRUE(out.state == 1 || out.state == 3);
    left += out.state == 1;
  }
  EXPECT_NEAR(left / 20000.0, 0.5, 0.015);
  int right_wins = 0, ends = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto a = walk.step(0, r);
    const auto e = walk.step(4, r);
    if (a.terminal) {
      EXPECT_EQ(a.reward, 0.0);
    }
    if (e.terminal) {
      EXPECT_EQ(e.reward, 1.0);
      ++right_wins;
    }
    ends += a.terminal;
  }
  EXPECT_NEAR(ends / 2000.0, 0.5, 0.05);
  EXPECT_NEAR(right_wins / 2000.0, 0.5, 0.05);
}

TEST(RandomWalk, EpisodeEndsRightAboutHalfTheTime) {
  const random_walk walk;
  rng r(9);
  int right = 0;
  const int n = 10000;
  for (int e = 0; e < n; ++e) {
    std::size_t s = walk.start();
    for (;;) {
      const auto out = walk.step(s, r);
      if (out.terminal) {
        right += out.reward > 0;
        break;
      }
      s = out.state;
    }
  }
  EXPECT_NEAR(right / double(n), 0.5, 0.02);  // the true value of C
}

}  // namespace
}  // namespace gnp::rl

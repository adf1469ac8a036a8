#include "core/rng.hpp"

#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace gnp {
namespace {

// Golden values: a change here changes every run's results, so it must be deliberate.
TEST(Rng, SplitMix64GoldenValues) {
  std::uint64_t s = 0;
  EXPECT_EQ(splitmix64(s), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(s), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(splitmix64(s), 0x06c45d188009454fULL);
}

TEST(Rng, StreamGoldenValues) {
  rng r = rng::stream(42, {7, 3, tag("vary")});
  const std::vector<std::uint64_t> got = {r.next(), r.next(), r.next()};
  rng again = rng::stream(42, {7, 3, tag("vary")});
  EXPECT_EQ(got, (std::vector<std::uint64_t>{again.next(), again.next(), again.next()}));
  // Stored once from this implementation; guards against accidental changes.
  EXPECT_EQ(got[0], 0xbe415fb063bc7d24ULL);
}

TEST(Rng, TagIsFnv1a) {
  EXPECT_EQ(tag(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(tag("a"), 0xaf63dc4c8601ec8cULL);
}

TEST(Rng, StreamsDifferByTagAndOrder) {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t g = 0; g < 30; ++g)
    for (std::uint64_t i = 0; i < 30; ++i)
      firsts.insert(rng::stream(1, {g, i}).next());
  EXPECT_EQ(firsts.size(), 900U);
  EXPECT_NE(rng::stream(1, {1, 2}).next(), rng::stream(1, {2, 1}).next());
  EXPECT_NE(rng::stream(1, {}).next(), rng::stream(2, {}).next());
}

TEST(Rng, UniformInUnitIntervalWithMeanHalf) {
  rng r(5);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

TEST(Rng, BelowIsUnbiasedAndInRange) {
  rng r(9);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const auto k = r.below(7);
    ASSERT_LT(k, 7U);
    ++counts[k];
  }
  for (const int c : counts)
    EXPECT_NEAR(c, 10000, 400);
  EXPECT_EQ(r.below(1), 0U);
}

TEST(Rng, BetweenInclusive) {
  rng r(3);
  bool lo = false, hi = false;
  for (int i = 0; i < 1000; ++i) {
    const auto v = r.between(-2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
    lo |= v == -2;
    hi |= v == 2;
  }
  EXPECT_TRUE(lo && hi);
}

TEST(Rng, NormalMoments) {
  rng r(11);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sq / n, 1.0, 0.01);
}

TEST(Rng, JsonRoundTripResumesTheSequence) {
  rng r(77);
  r.next();
  const nlohmann::json j = r;
  rng copy;
  j.get_to(copy);
  EXPECT_EQ(copy, r);
  EXPECT_EQ(copy.next(), r.next());
}

}  // namespace
}  // namespace gnp

#include "fuzzy/hedge.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gnp::fuzzy {
namespace {

TEST(Hedge, NamesParseBack) {
  for (const hedge h : all_hedges())
    EXPECT_EQ(parse_hedge(to_string(h)), h);
  EXPECT_EQ(all_hedges().size(), 6u);
  EXPECT_EQ(parse_hedge("not"), hedge::not_);
  EXPECT_FALSE(parse_hedge("rather"));
}

TEST(Hedge, Values) {
  EXPECT_DOUBLE_EQ(apply(hedge::not_, 0.3), 0.7);
  EXPECT_DOUBLE_EQ(apply(hedge::very, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(apply(hedge::somewhat, 0.25), 0.5);
  EXPECT_DOUBLE_EQ(apply(hedge::extremely, 0.25), 0.125);
  EXPECT_DOUBLE_EQ(apply(hedge::extremely, 0.75), 1.0 - 2.0 * 0.0625);
  EXPECT_DOUBLE_EQ(apply(hedge::seldom, 0.18), std::sqrt(0.09));
  EXPECT_DOUBLE_EQ(apply(hedge::seldom, 0.82), 1.0 - std::sqrt(0.09));
  EXPECT_EQ(apply(hedge::any, 0.1), 1.0);
  EXPECT_EQ(apply(hedge::any, std::nan("")), 1.0);
}

}  // namespace
}  // namespace gnp::fuzzy

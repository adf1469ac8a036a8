#include "fuzzy/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gnp::fuzzy {
namespace {

TEST(NumberText, ParsesNumbersAndSpecials) {
  EXPECT_EQ(parse_number("-180.000"), -180.0);
  EXPECT_EQ(parse_number("+2.5"), 2.5);
  EXPECT_EQ(parse_number("1e-3"), 1e-3);
  EXPECT_TRUE(std::isnan(*parse_number("nan")));
  EXPECT_EQ(parse_number("-inf"), -INFINITY);
  EXPECT_FALSE(parse_number("1.5x"));
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("infinity"));
}

TEST(NumberText, ShortestTextReadsBackExactly) {
  for (const double x : {0.1, 1.0 / 3.0, -240.0, 1e-300, 123456789.125})
    EXPECT_EQ(parse_number(format_number(x)), x);
  EXPECT_EQ(format_number(-180.0), "-180");
  EXPECT_EQ(format_number(std::nan("")), "nan");
}

TEST(NumberText, FixedLikeFuzzylite) {
  EXPECT_EQ(format_fixed(2.0 / 3.0, 3), "0.667");
  EXPECT_EQ(format_fixed(-1e-12, 9), "0.000000000");
  EXPECT_EQ(format_fixed(-INFINITY, 3), "-inf");
  EXPECT_EQ(format_fixed(std::nan(""), 3), "nan");
}

}  // namespace
}  // namespace gnp::fuzzy

#include "fuzzy/norm.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gnp::fuzzy {
namespace {

TEST(Norm, NamesParseBack) {
  for (const t_norm n : all_t_norms())
    EXPECT_EQ(parse_t_norm(to_string(n)), n);
  for (const s_norm n : all_s_norms())
    EXPECT_EQ(parse_s_norm(to_string(n)), n);
  EXPECT_EQ(all_t_norms().size(), 7u);
  EXPECT_EQ(all_s_norms().size(), 9u);
  EXPECT_FALSE(parse_t_norm("Maximum"));
  EXPECT_FALSE(parse_s_norm("Minimum"));
}

TEST(Norm, TNormValues) {
  EXPECT_EQ(compute(t_norm::minimum, 0.3, 0.6), 0.3);
  EXPECT_DOUBLE_EQ(compute(t_norm::algebraic_product, 0.5, 0.6), 0.3);
  EXPECT_DOUBLE_EQ(compute(t_norm::bounded_difference, 0.5, 0.7), 0.2);
  EXPECT_EQ(compute(t_norm::bounded_difference, 0.2, 0.3), 0.0);
  EXPECT_EQ(compute(t_norm::drastic_product, 1.0, 0.4), 0.4);
  EXPECT_EQ(compute(t_norm::drastic_product, 0.9, 0.4), 0.0);
  EXPECT_DOUBLE_EQ(compute(t_norm::einstein_product, 0.5, 0.5), 0.25 / 1.25);
  EXPECT_DOUBLE_EQ(compute(t_norm::hamacher_product, 0.5, 0.5), 0.25 / 0.75);
  EXPECT_EQ(compute(t_norm::hamacher_product, 0.0, 0.0), 0.0);
  EXPECT_EQ(compute(t_norm::nilpotent_minimum, 0.6, 0.5), 0.5);
  EXPECT_EQ(compute(t_norm::nilpotent_minimum, 0.5, 0.5), 0.0);
}

TEST(Norm, SNormValues) {
  EXPECT_EQ(compute(s_norm::maximum, 0.3, 0.6), 0.6);
  EXPECT_DOUBLE_EQ(compute(s_norm::algebraic_sum, 0.5, 0.5), 0.75);
  EXPECT_EQ(compute(s_norm::bounded_sum, 0.7, 0.6), 1.0);
  EXPECT_EQ(compute(s_norm::drastic_sum, 0.0, 0.6), 0.6);
  EXPECT_EQ(compute(s_norm::drastic_sum, 0.1, 0.6), 1.0);
  EXPECT_DOUBLE_EQ(compute(s_norm::einstein_sum, 0.5, 0.5), 1.0 / 1.25);
  EXPECT_DOUBLE_EQ(compute(s_norm::hamacher_sum, 0.5, 0.5), 0.5 / 0.75);
  EXPECT_EQ(compute(s_norm::hamacher_sum, 1.0, 1.0), 1.0);
  EXPECT_EQ(compute(s_norm::nilpotent_maximum, 0.3, 0.4), 0.4);
  EXPECT_EQ(compute(s_norm::nilpotent_maximum, 0.6, 0.4), 1.0);
  EXPECT_DOUBLE_EQ(compute(s_norm::normalized_sum, 0.7, 0.6), 1.0);
  EXPECT_DOUBLE_EQ(compute(s_norm::normalized_sum, 0.2, 0.3), 0.5);
  EXPECT_DOUBLE_EQ(compute(s_norm::unbounded_sum, 0.7, 0.6), 1.3);
}

TEST(Norm, MinimumAndMaximumIgnoreNaN) {
  const double nan = std::nan("");
  EXPECT_EQ(compute(t_norm::minimum, nan, 0.4), 0.4);
  EXPECT_EQ(compute(s_norm::maximum, 0.4, nan), 0.4);
}

}  // namespace
}  // namespace gnp::fuzzy

#include "core/statistics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace gnp {
namespace {

TEST(StudentT, QuantilesMatchTheTables) {
  // Two-sided 95% critical values (any statistics textbook's t table).
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.3027, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.7764, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.2622, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 29), 2.0452, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.995, 4), 4.6041, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.95996, 1e-4);
  EXPECT_EQ(student_t_quantile(0.5, 3), 0.0);
  EXPECT_DOUBLE_EQ(student_t_quantile(0.025, 4), -student_t_quantile(0.975, 4));
}

TEST(StudentT, CdfIsSymmetricAndInvertsTheQuantile) {
  EXPECT_DOUBLE_EQ(student_t_cdf(0.0, 5), 0.5);
  EXPECT_NEAR(student_t_cdf(1.3, 7) + student_t_cdf(-1.3, 7), 1.0, 1e-15);
  // dof 1 is the Cauchy distribution: atan in closed form.
  EXPECT_NEAR(student_t_cdf(2.0, 1), 0.5 + std::atan(2.0) / M_PI, 1e-12);
  for (const double p : {0.6, 0.9, 0.975, 0.999})
    EXPECT_NEAR(student_t_cdf(student_t_quantile(p, 3), 3), p, 1e-12);
}

TEST(StudentT, RefusesBadArguments) {
  EXPECT_THROW(student_t_quantile(0.0, 3), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(0.9, 0), std::invalid_argument);
  EXPECT_THROW(student_t_cdf(1.0, -1), std::invalid_argument);
}

TEST(ConfidenceInterval, MeanPlusMinusTTimesTheStandardError) {
  const confidence_interval ci = mean_confidence_interval({1, 2, 3, 4, 5});
  EXPECT_EQ(ci.n, 5u);
  EXPECT_DOUBLE_EQ(ci.mean, 3.0);
  EXPECT_NEAR(ci.sd, std::sqrt(2.5), 1e-15);
  EXPECT_NEAR(ci.half_width, 2.776445 * std::sqrt(2.5) / std::sqrt(5.0), 1e-5);
  EXPECT_DOUBLE_EQ(ci.low, ci.mean - ci.half_width);
  EXPECT_DOUBLE_EQ(ci.high, ci.mean + ci.half_width);
  // Two seeds: t = 12.706 makes a wide but finite interval.
  const confidence_interval two = mean_confidence_interval({1.0, 2.0});
  EXPECT_NEAR(two.half_width, 12.7062 * std::sqrt(0.5) / std::sqrt(2.0), 1e-3);
  // A 99% interval is wider.
  EXPECT_GT(mean_confidence_interval({1, 2, 3, 4, 5}, 0.99).half_width, ci.half_width);
}

TEST(ConfidenceInterval, EqualValuesGiveAZeroWidth) {
  const confidence_interval ci = mean_confidence_interval({0.25, 0.25, 0.25});
  EXPECT_EQ(ci.mean, 0.25);
  EXPECT_EQ(ci.half_width, 0.0);
}

TEST(ConfidenceInterval, UndefinedValuesAreLeftOutAndSmallSamplesHaveNoWidth) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const confidence_interval ci = mean_confidence_interval({1.0, nan, 3.0});
  EXPECT_EQ(ci.n, 2u);
  EXPECT_DOUBLE_EQ(ci.mean, 2.0);
  EXPECT_TRUE(std::isfinite(ci.half_width));
  const confidence_interval one = mean_confidence_interval({4.0});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, 4.0);
  EXPECT_TRUE(std::isnan(one.half_width));
  EXPECT_TRUE(std::isnan(one.sd));
  const confidence_interval none = mean_confidence_interval({nan});
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_THROW(mean_confidence_interval({1.0, 2.0}, 1.0), std::invalid_argument);
}

TEST(ConfidenceInterval, SameSampleSameBits) {
  const std::vector<double> v{0.1, 0.7, 0.30000000000000004, 1e-9, 12.5};
  const confidence_interval a = mean_confidence_interval(v), b = mean_confidence_interval(v);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.half_width, b.half_width);
}

}  // namespace
}  // namespace gnp

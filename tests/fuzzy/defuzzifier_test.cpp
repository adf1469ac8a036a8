#include "fuzzy/defuzzifier.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gnp::fuzzy {
namespace {

defuzzifier make(defuzzifier_kind k, int resolution) {
  defuzzifier d;
  d.kind = k;
  d.resolution = resolution;
  return d;
}

TEST(Defuzzifier, NamesParseBack) {
  for (const defuzzifier_kind k : all_defuzzifier_kinds())
    EXPECT_EQ(parse_defuzzifier_kind(to_string(k)), k);
  EXPECT_EQ(parse_weighted_type("TakagiSugeno"), weighted_type::takagi_sugeno);
  EXPECT_FALSE(make(defuzzifier_kind::weighted_sum, 1).integral());
  EXPECT_TRUE(make(defuzzifier_kind::bisector, 1).integral());
}

TEST(Defuzzifier, CentroidOfASymmetricShapeIsItsCentre) {
  auto tri = [](double x) { return std::max(0.0, 1.0 - std::abs(x - 3.0)); };
  EXPECT_NEAR(defuzzify_integral(make(defuzzifier_kind::centroid, 1000), tri, 0.0, 10.0), 3.0,
              1e-9);
  EXPECT_NEAR(defuzzify_integral(make(defuzzifier_kind::bisector, 1000), tri, 0.0, 10.0), 3.0,
              0.02);
}

TEST(Defuzzifier, MaximaOfAPlateau) {
  // mu = 1 on [2, 4], 0.5 elsewhere in [0, 10]; 10 samples at 0.5, 1.5, ..., 9.5.
  auto plateau = [](double x) { return (x >= 2.0 && x <= 4.0) ? 1.0 : 0.5; };
  EXPECT_EQ(defuzzify_integral(make(defuzzifier_kind::smallest_of_maximum, 10), plateau, 0, 10),
            2.5);
  EXPECT_EQ(defuzzify_integral(make(defuzzifier_kind::largest_of_maximum, 10), plateau, 0, 10),
            3.5);
  EXPECT_EQ(defuzzify_integral(make(defuzzifier_kind::mean_of_maximum, 10), plateau, 0, 10), 3.0);
}

TEST(Defuzzifier, SamplesMidpoints) {
  std::vector<double> xs;
  auto record = [&](double x) {
    xs.push_back(x);
    return 1.0;
  };
  defuzzify_integral(make(defuzzifier_kind::centroid, 4), record, 0.0, 2.0);
  EXPECT_EQ(xs, (std::vector<double>{0.25, 0.75, 1.25, 1.75}));
}

TEST(Defuzzifier, InfiniteRangesGiveNaN) {
  auto one = [](double) { return 1.0; };
  EXPECT_TRUE(
      std::isnan(defuzzify_integral(make(defuzzifier_kind::centroid, 10), one, 0.0, INFINITY)));
  auto zero = [](double) { return 0.0; };
  EXPECT_TRUE(std::isnan(defuzzify_integral(make(defuzzifier_kind::centroid, 10), zero, 0.0, 1.0)));
}

}  // namespace
}  // namespace gnp::fuzzy

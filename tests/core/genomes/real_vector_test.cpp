#include "core/genomes/real_vector.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp {
namespace {

TEST(RealVector, RandomWithinBoundsAndJsonRoundTrip) {
  const real_vector_space space(5, -1.0, 2.0);
  rng r(3);
  const real_vector g = space.random(r);
  ASSERT_EQ(g.values.size(), 5U);
  for (const double v : g.values) {
    EXPECT_GE(v, -1.0);
    EXPECT_LT(v, 2.0);
  }
  const nlohmann::json j = g;
  EXPECT_EQ(j.get<real_vector>(), g);
  EXPECT_EQ(genome_hash(j.get<real_vector>()), genome_hash(g));
}

TEST(RealVector, HashDependsOnContentOnly) {
  real_vector a{{1.0, 2.0}}, b{{1.0, 2.0}}, c{{2.0, 1.0}};
  EXPECT_EQ(genome_hash(a), genome_hash(b));
  EXPECT_NE(genome_hash(a), genome_hash(c));
  EXPECT_EQ(genome_hash(real_vector{{0.0}}), genome_hash(real_vector{{-0.0}}));
}

TEST(RealVector, SpaceValidation) {
  EXPECT_THROW(real_vector_space(3, 1.0, 1.0), input_error);
  const auto resolved = real_vector_space::param_schema().resolve({{"dimension", 3}}, "genome");
  EXPECT_EQ(real_vector_space(resolved).dimension(), 3U);
  EXPECT_THROW(real_vector_space::param_schema().resolve({{"dimension", 0}}, "genome"),
               input_error);
}

TEST(RealVector, BadJsonIsRefusedWithField) {
  try {
    nlohmann::json({{"values", {1.0, "x"}}}).get<real_vector>();
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "values[1]: must be a number");
  }
}

}  // namespace
}  // namespace gnp

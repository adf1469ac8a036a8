#include "core/genomes/real_vector_operators.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gnp {
namespace {

// Stored once from this implementation.
constexpr std::uint64_t k_golden_sbx = 14967398200359142991ULL;
constexpr std::uint64_t k_golden_blend = 361251930720817427ULL;
constexpr std::uint64_t k_golden_gaussian = 9383741548167140125ULL;
constexpr std::uint64_t k_golden_polynomial = 14360585823493915541ULL;
const real_vector_space space(4, -5.0, 5.0);
const real_vector parent_a{{-1.0, 0.5, 2.0, 4.0}};
const real_vector parent_b{{1.0, 0.5, -3.0, 4.5}};

void expect_in_bounds(const real_vector& g) {
  for (const double v : g.values) {
    EXPECT_GE(v, space.lower());
    EXPECT_LE(v, space.upper());
  }
}

// FNV-1a over the coordinates' bytes, written out here so that the stored values check the
// operators alone, whatever genome_hash becomes.
std::uint64_t coordinates_hash(const real_vector& g) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (double v : g.values) {
    if (v == 0.0) v = 0.0;
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    for (std::size_t i = 0; i < sizeof v; ++i) {
      h ^= p[i];
      h *= 0x100000001b3ULL;
    }
  }
  return h;
}

std::uint64_t fingerprint(const real_vector& a, const real_vector& b = {}) {
  return coordinates_hash(a) ^ (coordinates_hash(b) * 31);
}

// Stability tests: a fixed seed must keep giving the same offspring. A change of these values
// changes every run's results and must be a deliberate, reviewed change.
TEST(RealVectorOperators, SbxStability) {
  const sbx_crossover op(space, 15.0, 1.0, 0.5);
  rng r(2024);
  auto [c1, c2] = op.apply(parent_a, parent_b, r);
  expect_in_bounds(c1);
  expect_in_bounds(c2);
  // Coordinates equal in both parents stay equal.
  EXPECT_EQ(c1.values[1], 0.5);
  EXPECT_EQ(c2.values[1], 0.5);
  EXPECT_EQ(fingerprint(c1, c2), k_golden_sbx);
}

TEST(RealVectorOperators, SbxKeepsTheMeanOfEachCoordinate) {
  const sbx_crossover op(space, 2.0, 1.0, 1.0);
  rng r(5);
  for (int k = 0; k < 100; ++k) {
    auto [c1, c2] = op.apply(parent_a, parent_b, r);
    // Away from the bounds SBX is symmetric about the parents' mean.
    EXPECT_NEAR(c1.values[0] + c2.values[0], parent_a.values[0] + parent_b.values[0], 1e-9);
  }
}

TEST(RealVectorOperators, BlendStability) {
  const blend_crossover op(space, 0.5);
  rng r(7);
  auto [c1, c2] = op.apply(parent_a, parent_b, r);
  expect_in_bounds(c1);
  expect_in_bounds(c2);
  EXPECT_GE(c1.values[0], -2.0);
  EXPECT_LE(c1.values[0], 2.0);
  EXPECT_EQ(fingerprint(c1, c2), k_golden_blend);
}

TEST(RealVectorOperators, GaussianStability) {
  const gaussian_mutation op(space, 0.1, 0.5);
  real_vector g = parent_a;
  rng r(11);
  op.apply(g, r);
  expect_in_bounds(g);
  EXPECT_NE(g, parent_a);
  EXPECT_EQ(fingerprint(g), k_golden_gaussian);
}

TEST(RealVectorOperators, PolynomialStability) {
  const polynomial_mutation op(space, 20.0, 1.0);
  real_vector g = parent_a;
  rng r(13);
  op.apply(g, r);
  expect_in_bounds(g);
  for (std::size_t i = 0; i < g.values.size(); ++i)
    EXPECT_NE(g.values[i], parent_a.values[i]);
  EXPECT_EQ(fingerprint(g), k_golden_polynomial);
}

TEST(RealVectorOperators, PolynomialRateZeroMeansOneOverDimension) {
  const polynomial_mutation op(space, 20.0, 0.0);
  rng r(17);
  int changed = 0;
  for (int k = 0; k < 4000; ++k) {
    real_vector g = parent_a;
    op.apply(g, r);
    for (std::size_t i = 0; i < 4; ++i)
      changed += g.values[i] != parent_a.values[i];
  }
  EXPECT_NEAR(changed / 4000.0, 1.0, 0.08);  // one coordinate per application on average
}

}  // namespace
}  // namespace gnp

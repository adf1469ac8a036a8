#pragma once
// Variation operators of the real-vector genome.
//
// - sbx: simulated binary crossover (Deb and Agrawal 1995) with distribution index `eta`, applied
//   per coordinate with probability `per_gene` (the pair is copied unchanged with probability
//   1 - `probability`); children are clamped to the bounds.
// - blend: BLX-alpha; each child coordinate uniform in [min - alpha d, max + alpha d], d = |a - b|.
// - gaussian: adds N(0, sigma * (upper - lower)) to each coordinate with probability `per_gene`.
// - polynomial: Deb's bounded polynomial mutation with index `eta`, per coordinate with
//   probability `per_gene` (null: 1 / dimension).

#include <utility>

#include "core/genomes/real_vector.hpp"
#include "core/operators.hpp"

namespace gnp {

class sbx_crossover final : public crossover<real_vector> {
 public:
  sbx_crossover(const real_vector_space& space, double eta, double probability, double per_gene);
  std::pair<real_vector, real_vector> apply(const real_vector& a, const real_vector& b,
                                            rng& r) const override;
  void apply_into(const real_vector& a, const real_vector& b, real_vector& c1, real_vector& c2,
                  rng& r) const override;

 private:
  const real_vector_space& m_space;
  double m_eta, m_probability, m_per_gene;
};

class blend_crossover final : public crossover<real_vector> {
 public:
  blend_crossover(const real_vector_space& space, double alpha);
  std::pair<real_vector, real_vector> apply(const real_vector& a, const real_vector& b,
                                            rng& r) const override;

 private:
  const real_vector_space& m_space;
  double m_alpha;
};

class gaussian_mutation final : public mutation<real_vector> {
 public:
  gaussian_mutation(const real_vector_space& space, double sigma, double per_gene);
  void apply(real_vector& g, rng& r) const override;

 private:
  const real_vector_space& m_space;
  double m_sigma, m_per_gene;
};

class polynomial_mutation final : public mutation<real_vector> {
 public:
  polynomial_mutation(const real_vector_space& space, double eta, double per_gene);
  void apply(real_vector& g, rng& r) const override;

 private:
  const real_vector_space& m_space;
  double m_eta, m_per_gene;
};

}  // namespace gnp

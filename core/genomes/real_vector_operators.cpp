#include "core/genomes/real_vector_operators.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/experiment_kind.hpp"
#include "core/stages/standard_stages.hpp"

namespace gnp {

sbx_crossover::sbx_crossover(const real_vector_space& space, double eta, double probability,
                             double per_gene)
    : m_space(space), m_eta(eta), m_probability(probability), m_per_gene(per_gene) {}

std::pair<real_vector, real_vector> sbx_crossover::apply(const real_vector& a, const real_vector& b,
                                                         rng& r) const {
  std::pair<real_vector, real_vector> children;
  apply_into(a, b, children.first, children.second, r);
  return children;
}

void sbx_crossover::apply_into(const real_vector& a, const real_vector& b, real_vector& c1,
                               real_vector& c2, rng& r) const {
  c1.values.assign(a.values.begin(), a.values.end());
  c2.values.assign(b.values.begin(), b.values.end());
  if (!r.bernoulli(m_probability)) return;
  const double lo = m_space.lower(), hi = m_space.upper();
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    // Draw every number even for skipped coordinates, so one coordinate's outcome does not
    // shift the random numbers of the next.
    const double u_apply = r.uniform();
    const double u = r.uniform();
    const double u_swap = r.uniform();
    const double x1 = std::min(a.values[i], b.values[i]);
    const double x2 = std::max(a.values[i], b.values[i]);
    if (u_apply >= m_per_gene || x2 - x1 < 1e-14) continue;
    // Bounded SBX (Deb and Beyer 2001): the spread distribution is truncated at the bounds.
    const double d = x2 - x1;
    auto child = [&](double beta_bound) {
      const double alpha = 2.0 - std::pow(beta_bound, -(m_eta + 1.0));
      const double betaq = u <= 1.0 / alpha
                               ? std::pow(u * alpha, 1.0 / (m_eta + 1.0))
                               : std::pow(1.0 / (2.0 - u * alpha), 1.0 / (m_eta + 1.0));
      return betaq;
    };
    const double beta_lo = 1.0 + 2.0 * (x1 - lo) / d;
    const double beta_hi = 1.0 + 2.0 * (hi - x2) / d;
    double y1 = 0.5 * ((x1 + x2) - child(beta_lo) * d);
    double y2 = 0.5 * ((x1 + x2) + child(beta_hi) * d);
    y1 = m_space.clamp(y1);
    y2 = m_space.clamp(y2);
    if (u_swap < 0.5) std::swap(y1, y2);
    c1.values[i] = y1;
    c2.values[i] = y2;
  }
}

blend_crossover::blend_crossover(const real_vector_space& space, double alpha)
    : m_space(space), m_alpha(alpha) {}

std::pair<real_vector, real_vector> blend_crossover::apply(const real_vector& a,
                                                           const real_vector& b, rng& r) const {
  real_vector c1 = a, c2 = b;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    const double x1 = std::min(a.values[i], b.values[i]);
    const double x2 = std::max(a.values[i], b.values[i]);
    const double d = x2 - x1;
    c1.values[i] = m_space.clamp(r.uniform(x1 - m_alpha * d, x2 + m_alpha * d));
    c2.values[i] = m_space.clamp(r.uniform(x1 - m_alpha * d, x2 + m_alpha * d));
  }
  return {c1, c2};
}

gaussian_mutation::gaussian_mutation(const real_vector_space& space, double sigma, double per_gene)
    : m_space(space), m_sigma(sigma), m_per_gene(per_gene) {}

void gaussian_mutation::apply(real_vector& g, rng& r) const {
  const double scale = m_sigma * (m_space.upper() - m_space.lower());
  for (auto& v : g.values) {
    const bool hit = r.uniform() < m_per_gene;
    const double z = r.normal();
    if (hit) v = m_space.clamp(v + scale * z);
  }
}

polynomial_mutation::polynomial_mutation(const real_vector_space& space, double eta,
                                         double per_gene)
    : m_space(space), m_eta(eta), m_per_gene(per_gene) {}

void polynomial_mutation::apply(real_vector& g, rng& r) const {
  const double lo = m_space.lower(), hi = m_space.upper(), range = hi - lo;
  const double p = m_per_gene > 0 ? m_per_gene : 1.0 / static_cast<double>(g.values.size());
  for (auto& v : g.values) {
    const bool hit = r.uniform() < p;
    const double u = r.uniform();
    if (!hit) continue;
    const double d1 = (v - lo) / range, d2 = (hi - v) / range;
    const double power = 1.0 / (m_eta + 1.0);
    double dq;
    if (u < 0.5) {
      const double val = 2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - d1, m_eta + 1.0);
      dq = std::pow(val, power) - 1.0;
    } else {
      const double val = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - d2, m_eta + 1.0);
      dq = 1.0 - std::pow(val, power);
    }
    v = m_space.clamp(v + dq * range);
  }
}

namespace {

using space_t = real_vector_space;

nlohmann::json default_pipeline() {
  return nlohmann::json::parse(R"([
    {"id": "evaluate"},
    {"id": "log"},
    {"id": "checkpoint"},
    {"id": "select", "params": {"tournament_size": 2}},
    {"id": "vary", "params": {"elites": 2, "crossover": "sbx", "mutation": "polynomial"}}
  ])");
}

[[maybe_unused]] const bool real_vector_operators_registered = [] {
  crossover_registry<real_vector>().add(
      {"sbx", "Simulated binary crossover (bounded).",
       schema()
           .number("eta", 15.0, 0.0, 1000.0, "distribution index; larger keeps children closer")
           .number("probability", 0.9, 0.0, 1.0, "probability that a pair is crossed at all")
           .number("per_gene", 0.5, 0.0, 1.0, "probability per coordinate"),
       [](const nlohmann::json& p, const space_t& s) -> std::unique_ptr<crossover<real_vector>> {
         return std::make_unique<sbx_crossover>(s, p.at("eta").get<double>(),
                                                p.at("probability").get<double>(),
                                                p.at("per_gene").get<double>());
       }});
  crossover_registry<real_vector>().add(
      {"blend", "BLX-alpha blend crossover.",
       schema().number("alpha", 0.5, 0.0, 10.0, "extension of the parents' interval"),
       [](const nlohmann::json& p, const space_t& s) -> std::unique_ptr<crossover<real_vector>> {
         return std::make_unique<blend_crossover>(s, p.at("alpha").get<double>());
       }});
  mutation_registry<real_vector>().add(
      {"gaussian", "Gaussian mutation, sd relative to the bounds' width.",
       schema()
           .number("sigma", 0.05, 0.0, 10.0, "standard deviation as a fraction of upper - lower")
           .number("per_gene", 0.1, 0.0, 1.0, "probability per coordinate"),
       [](const nlohmann::json& p, const space_t& s) -> std::unique_ptr<mutation<real_vector>> {
         return std::make_unique<gaussian_mutation>(s, p.at("sigma").get<double>(),
                                                    p.at("per_gene").get<double>());
       }});
  mutation_registry<real_vector>().add(
      {"polynomial", "Bounded polynomial mutation.",
       schema()
           .number("eta", 20.0, 0.0, 1000.0, "distribution index; larger makes smaller steps")
           .number("per_gene", 0.0, 0.0, 1.0, "probability per coordinate; 0 means 1/dimension"),
       [](const nlohmann::json& p, const space_t& s) -> std::unique_ptr<mutation<real_vector>> {
         return std::make_unique<polynomial_mutation>(s, p.at("eta").get<double>(),
                                                      p.at("per_gene").get<double>());
       }});
  register_standard_stages<real_vector>();
  static const basic_experiment_kind<real_vector> kind(default_pipeline());
  add_experiment_kind("real-vector", &kind);
  return true;
}();

}  // namespace
}  // namespace gnp

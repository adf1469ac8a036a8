#include "control/fuzzy_partition.hpp"

#include <algorithm>
#include <cmath>

#include <sstream>

#include "core/error.hpp"

namespace gnp::control {
namespace {

// Triangle and Trapezoid exactly as fuzzy::term::membership computes them for a finite x and
// finite vertices, inlined: the partition evaluates every term of every input on every step.
inline double triangle(const double* p, double h, double x) {
  using fuzzy::is_eq, fuzzy::is_gt, fuzzy::is_lt;
  const double a = p[0], b = p[1], c = p[2];
  if (is_lt(x, a) || is_gt(x, c)) return h * 0.0;
  if (is_eq(x, b)) return h * 1.0;
  if (is_lt(x, b)) return h * (x - a) / (b - a);
  return h * (c - x) / (c - b);
}

inline double trapezoid(const double* p, double h, double x) {
  using fuzzy::is_gt, fuzzy::is_le, fuzzy::is_lt;
  const double a = p[0], b = p[1], c = p[2], d = p[3];
  if (is_lt(x, a) || is_gt(x, d)) return h * 0.0;
  if (is_lt(x, b)) {
    const double r = (x - a) / (b - a);
    return h * (std::isnan(r) ? 1.0 : (1.0 < r ? 1.0 : r));
  }
  if (is_le(x, c)) return h * 1.0;
  if (is_lt(x, d)) return h * (d - x) / (d - c);
  return h * 0.0;
}

}  // namespace

fuzzy_partition::fuzzy_partition(const fuzzy::system& s, const std::string& where) {
  const std::vector<sensor> bound = bind_inputs(s, where);
  std::size_t offset = 0;
  for (std::size_t i = 0; i < s.inputs.size(); ++i) {
    const fuzzy::input_variable& v = s.inputs[i];
    const std::string var = "InputVariable " + v.name;
    if (v.terms.empty()) throw input_error(where, var + ": has no terms");
    // A sampled check: a gap narrower than the step would go unnoticed, but such a partition is
    // a typo in practice and the controllers still never divide by a zero sum (firing clamps).
    constexpr int samples = 4000;
    for (int k = 0; k <= samples; ++k) {
      const double x = v.minimum + (v.maximum - v.minimum) * k / samples;
      double sum = 0.0;
      for (const auto& t : v.terms) {
        const double mu = t.membership(x);
        if (mu == mu && mu > 0.0) sum += mu;
      }
      if (!(sum > 0.0)) {
        std::ostringstream os;
        os << var << ": no term covers " << x;
        throw input_error(where, os.str());
      }
    }
    input in{bound[i], v.minimum, v.maximum, v.terms, {}};
    for (const auto& t : v.terms) {
      // Only finite vertices are inlined (the infinite shoulders have branches of their own).
      inline_term it{inline_term::other, {0, 0, 0, 0}, t.height()};
      const auto& p = t.parameters();
      bool finite = true;
      for (std::size_t k = 0; k < p.size() && k < 4; ++k) {
        it.p[k] = p[k];
        finite = finite && std::isfinite(p[k]);
      }
      if (finite && t.kind() == fuzzy::term_kind::triangle) it.kind = inline_term::triangle;
      if (finite && t.kind() == fuzzy::term_kind::trapezoid) it.kind = inline_term::trapezoid;
      in.inlined.push_back(it);
    }
    m_inputs.push_back(std::move(in));
    m_first.push_back(offset);
    offset += v.terms.size();
    m_rules *= v.terms.size();
    if (m_rules > 100000) throw input_error(where, "more than 100000 rules in the partition");
  }
  m_mu.assign(offset, 0.0);
  m_active.reserve(m_rules);
  m_strength.reserve(m_rules);
  m_next_active.reserve(m_rules);
  m_next_strength.reserve(m_rules);
}

void fuzzy_partition::memberships(std::size_t i, const sim::observation& obs) noexcept {
  const input& in = m_inputs[i];
  double x = read_sensor(in.bound, obs);
  x = x < in.minimum ? in.minimum : (x > in.maximum ? in.maximum : x);
  if (x != x) x = in.minimum;
  double* mu = m_mu.data() + m_first[i];
  for (std::size_t k = 0; k < in.terms.size(); ++k) {
    const inline_term& t = in.inlined[k];
    const double m = t.kind == inline_term::triangle    ? triangle(t.p, t.height, x)
                     : t.kind == inline_term::trapezoid ? trapezoid(t.p, t.height, x)
                                                        : in.terms[k].membership(x);
    mu[k] = m > 0.0 ? m : 0.0;
  }
}

void fuzzy_partition::firing(const sim::observation& obs, std::span<double> out) noexcept {
  for (std::size_t i = 0; i < m_inputs.size(); ++i)
    memberships(i, obs);
  // Only the rules whose every term has a positive membership fire (at most 2^inputs with the
  // shipped partitions of unity, out of up to 105), so the grid is expanded over those terms
  // alone. Each product is formed in the order of the inputs, as a full expansion would, and
  // the rules come out in ascending order, so the strengths are the same bits either way.
  m_active.assign(1, 0);
  m_strength.assign(1, 1.0);
  for (std::size_t i = 0; i < m_inputs.size(); ++i) {
    const std::size_t t = m_inputs[i].terms.size();
    const double* mu = m_mu.data() + m_first[i];
    m_next_active.clear();
    m_next_strength.clear();
    for (std::size_t r = 0; r < m_active.size(); ++r)
      for (std::size_t k = 0; k < t; ++k)
        if (mu[k] > 0.0) {
          m_next_active.push_back(m_active[r] * t + k);
          m_next_strength.push_back(m_strength[r] * mu[k]);
        }
    m_active.swap(m_next_active);
    m_strength.swap(m_next_strength);
  }
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t r = 0; r < m_active.size(); ++r)
    out[m_active[r]] = m_strength[r];
}

std::size_t fuzzy_partition::winner(const sim::observation& obs) noexcept {
  std::size_t rule = 0;
  for (std::size_t i = 0; i < m_inputs.size(); ++i) {
    memberships(i, obs);
    const double* mu = m_mu.data() + m_first[i];
    std::size_t best = 0;
    for (std::size_t k = 1; k < m_inputs[i].terms.size(); ++k)
      if (mu[k] > mu[best]) best = k;
    rule = rule * m_inputs[i].terms.size() + best;
  }
  return rule;
}

std::string fuzzy_partition::rule_name(std::size_t rule) const {
  std::vector<std::size_t> k(m_inputs.size());
  for (std::size_t i = m_inputs.size(); i-- > 0;) {
    k[i] = rule % m_inputs[i].terms.size();
    rule /= m_inputs[i].terms.size();
  }
  std::string out;
  for (std::size_t i = 0; i < m_inputs.size(); ++i)
    out += (i == 0 ? "" : " and ") + std::string(to_string(m_inputs[i].bound)) + " is " +
           m_inputs[i].terms[k[i]].name();
  return out;
}

}  // namespace gnp::control

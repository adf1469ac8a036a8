#include "control/fuzzy_partition.hpp"

#include <sstream>

#include "core/error.hpp"

namespace gnp::control {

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
    m_inputs.push_back({bound[i], v.minimum, v.maximum, v.terms});
    m_first.push_back(offset);
    offset += v.terms.size();
    m_rules *= v.terms.size();
    if (m_rules > 100000) throw input_error(where, "more than 100000 rules in the partition");
  }
  m_mu.assign(offset, 0.0);
}

void fuzzy_partition::memberships(std::size_t i, const sim::observation& obs) noexcept {
  const input& in = m_inputs[i];
  double x = read_sensor(in.bound, obs);
  x = x < in.minimum ? in.minimum : (x > in.maximum ? in.maximum : x);
  if (x != x) x = in.minimum;
  double* mu = m_mu.data() + m_first[i];
  for (std::size_t k = 0; k < in.terms.size(); ++k) {
    const double m = in.terms[k].membership(x);
    mu[k] = m > 0.0 ? m : 0.0;
  }
}

void fuzzy_partition::firing(const sim::observation& obs, std::span<double> out) noexcept {
  for (std::size_t i = 0; i < m_inputs.size(); ++i)
    memberships(i, obs);
  // Expands the product grid in place, from the last input back to the first, so each level
  // reads only entries it has not overwritten yet.
  out[0] = 1.0;
  std::size_t size = 1;
  for (std::size_t i = 0; i < m_inputs.size(); ++i) {
    const std::size_t t = m_inputs[i].terms.size();
    const double* mu = m_mu.data() + m_first[i];
    for (std::size_t r = size; r-- > 0;) {
      const double base = out[r];
      for (std::size_t k = t; k-- > 0;)
        out[r * t + k] = base * mu[k];
    }
    size *= t;
  }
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

#include "fuzzy/engine.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace gnp::fuzzy {

engine::engine(fuzzy::system s) : m_system(std::move(s)) {
  validate(m_system);
  m_inputs.assign(m_system.inputs.size(), nan);
  m_outputs.resize(m_system.outputs.size());
  m_output_values.assign(m_system.outputs.size(), nan);
  restart();
}

std::size_t engine::input_index(std::string_view name) const {
  if (const auto i = m_system.find_input(name)) return *i;
  std::string known;
  for (const auto& v : m_system.inputs)
    known += (known.empty() ? "" : ", ") + v.name;
  throw input_error("", "no input variable '" + std::string(name) + "'; known: " + known);
}

std::size_t engine::output_index(std::string_view name) const {
  if (const auto i = m_system.find_output(name)) return *i;
  std::string known;
  for (const auto& v : m_system.outputs)
    known += (known.empty() ? "" : ", ") + v.name;
  throw input_error("", "no output variable '" + std::string(name) + "'; known: " + known);
}

void engine::set_input(std::size_t i, double value) noexcept {
  const input_variable& v = m_system.inputs[i];
  m_inputs[i] = v.lock_range ? clip(value, v.minimum, v.maximum) : value;
}

void engine::restart() noexcept {
  for (double& x : m_inputs)
    x = nan;
  for (auto& o : m_outputs) {
    o.value = nan;
    o.previous = nan;
    o.activated.clear();
  }
  for (double& x : m_output_values)
    x = nan;
}

double engine::activation_degree(std::size_t output, std::size_t term) const noexcept {
  const auto& agg = m_system.outputs[output].aggregation;
  double result = 0.0;
  for (const auto& a : m_outputs[output].activated) {
    if (a.term != term) continue;
    result = agg ? compute(*agg, result, a.degree) : result + a.degree;
  }
  return result;
}

double engine::condition_degree(const rule& r, const rule_block& b) {
  m_stack.clear();
  for (const condition_token& t : r.condition) {
    if (t.kind != condition_token::type::proposition) {
      const double right = m_stack.back();
      m_stack.pop_back();
      const double left = m_stack.back();
      m_stack.back() = t.kind == condition_token::type::and_op
                           ? compute(*b.conjunction, left, right)
                           : compute(*b.disjunction, left, right);
      continue;
    }
    const proposition& p = t.prop;
    const bool enabled =
        p.output ? m_system.outputs[p.variable].enabled : m_system.inputs[p.variable].enabled;
    if (!enabled) {
      m_stack.push_back(0.0);
      continue;
    }
    double degree;
    std::size_t h = p.hedges.size();
    if (h > 0 && p.hedges.back() == hedge::any) {
      degree = apply(hedge::any, nan);
      --h;
    } else if (p.output) {
      degree = activation_degree(p.variable, p.term);
    } else {
      degree = m_system.inputs[p.variable].terms[p.term].membership(m_inputs[p.variable], m_inputs,
                                                                    m_output_values);
    }
    while (h-- > 0)
      degree = apply(p.hedges[h], degree);
    m_stack.push_back(degree);
  }
  return m_stack.back();
}

void engine::process() {
  for (auto& o : m_outputs)
    o.activated.clear();
  for (const rule_block& b : m_system.rule_blocks) {
    if (!b.enabled) continue;
    for (const rule& r : b.rules) {
      const double degree = r.weight * condition_degree(r, b);
      if (!is_gt(degree, 0.0)) continue;
      // fuzzylite 6's Consequent::modify hedges the degree in place, and its examples' outputs
      // follow from that: a conclusion's hedges act on the degree the previous conclusion left
      // (in `a is very X and b is Y`, Y gets the squared degree too). A conclusion on a disabled
      // output is skipped, hedges included.
      double d = degree;
      for (const proposition& c : r.conclusions) {
        if (!m_system.outputs[c.variable].enabled) continue;
        for (std::size_t h = c.hedges.size(); h-- > 0;)
          d = apply(c.hedges[h], d);
        m_outputs[c.variable].activated.push_back({c.term, d, b.implication});
      }
    }
  }
  for (std::size_t i = 0; i < m_outputs.size(); ++i)
    defuzzify(i);
}

void engine::defuzzify(std::size_t i) {
  const output_variable& v = m_system.outputs[i];
  output_state& o = m_outputs[i];
  if (!v.enabled) return;
  if (std::isfinite(o.value)) o.previous = o.value;
  double result;
  if (o.activated.empty()) {
    result = (v.lock_previous && !std::isnan(o.previous)) ? o.previous : v.default_value;
  } else if (v.defuzz->integral()) {
    const s_norm agg = *v.aggregation;
    auto mu = [&](double x) {
      if (std::isnan(x)) return nan;
      double m = 0.0;
      for (const auto& a : o.activated) {
        const double y = v.terms[a.term].membership(x, m_inputs, m_output_values);
        m = compute(agg, m, std::isnan(x) ? nan : compute(*a.implication, y, a.degree));
      }
      return m;
    };
    result = defuzzify_integral(*v.defuzz, mu, v.minimum, v.maximum);
  } else {
    double sum = 0.0;
    double weights = 0.0;
    const bool takagi_sugeno = v.defuzz->type == weighted_type::takagi_sugeno;
    for (const auto& a : o.activated) {
      const double w = a.degree;
      const term& t = v.terms[a.term];
      const double z = takagi_sugeno
                           ? t.membership(w, m_inputs, m_output_values)
                           : t.tsukamoto(w, v.minimum, v.maximum, m_inputs, m_output_values);
      sum += w * z;
      weights += w;
    }
    result = v.defuzz->kind == defuzzifier_kind::weighted_average ? sum / weights : sum;
  }
  o.value = v.lock_range ? clip(result, v.minimum, v.maximum) : result;
  m_output_values[i] = o.value;
}

}  // namespace gnp::fuzzy

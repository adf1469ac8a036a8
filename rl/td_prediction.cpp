#include "rl/td_prediction.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "rl/learner_params.hpp"

namespace gnp::rl {

td0::td0(std::size_t states, double alpha, double gamma, double initial, step_size rule)
    : m_v(states, initial), m_visits(states, 0), m_alpha(alpha), m_gamma(gamma), m_rule(rule) {
  if (rule == step_size::constant) check_alpha(alpha, "alpha");
  check_unit(gamma, "gamma");
}

td_lambda::td_lambda(std::size_t states, double alpha, double gamma, double lambda, trace_kind kind,
                     double initial)
    : m_v(states, initial), m_e(states, kind), m_alpha(alpha), m_gamma(gamma), m_lambda(lambda) {
  check_alpha(alpha, "alpha");
  check_unit(gamma, "gamma");
  check_unit(lambda, "lambda");
}

double rms_error(const value_table& v, const std::vector<double>& truth) {
  if (truth.size() != v.states()) throw std::invalid_argument("rms_error: size mismatch");
  double sum = 0;
  for (std::size_t s = 0; s < truth.size(); ++s)
    sum += (v[s] - truth[s]) * (v[s] - truth[s]);
  return std::sqrt(sum / static_cast<double>(truth.size()));
}

}  // namespace gnp::rl

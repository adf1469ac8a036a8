#include "rl/monte_carlo_prediction.hpp"

#include <limits>

#include "rl/learner_params.hpp"

namespace gnp::rl {

monte_carlo_prediction::monte_carlo_prediction(std::size_t states, double alpha, double gamma,
                                               double initial, mc_visits visits)
    : m_v(states, initial), m_first(states), m_alpha(alpha), m_gamma(gamma), m_visits(visits) {
  check_alpha(alpha, "alpha");
  check_unit(gamma, "gamma");
  m_episode.reserve(64);
}

void monte_carlo_prediction::end_episode() {
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  if (m_visits == mc_visits::first) {
    std::fill(m_first.begin(), m_first.end(), none);
    for (std::size_t t = 0; t < m_episode.size(); ++t)
      if (m_first[m_episode[t].state] == none) m_first[m_episode[t].state] = t;
  }
  double g = 0;
  for (std::size_t t = m_episode.size(); t-- > 0;) {
    g = m_gamma * g + m_episode[t].reward;
    const std::size_t s = m_episode[t].state;
    if (m_visits == mc_visits::first && m_first[s] != t) continue;
    m_v[s] += m_alpha * (g - m_v[s]);
  }
  m_episode.clear();
}

}  // namespace gnp::rl

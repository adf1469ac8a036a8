#include "rl/environments/random_walk.hpp"

#include <stdexcept>

namespace gnp::rl {

random_walk::random_walk(std::size_t states) : m_states(states) {
  if (states == 0 || states % 2 == 0)
    throw std::invalid_argument("random_walk: states must be odd and >= 1");
}

std::vector<double> random_walk::true_values() const {
  std::vector<double> v(m_states);
  for (std::size_t i = 0; i < m_states; ++i)
    v[i] = static_cast<double>(i + 1) / static_cast<double>(m_states + 1);
  return v;
}

}  // namespace gnp::rl

#pragma once
// Constant-alpha Monte Carlo prediction (Sutton and Barto, 2nd ed., 6.1, eq. 6.1), the baseline
// TD(0) is compared with in Example 6.2:
//
//   at the end of an episode, for t = T-1 down to 0:  G <- gamma G + R_{t+1};
//   V(S_t) <- V(S_t) + alpha [G - V(S_t)]
//
// every-visit updates every occurrence of a state; first-visit only its first occurrence in the
// episode. The caller records each step's (state, reward) and calls end_episode.

#include <cstddef>
#include <vector>

#include "rl/q_table.hpp"

namespace gnp::rl {

enum class mc_visits { every, first };

class monte_carlo_prediction {
 public:
  /// Throws gnp::input_error for alpha outside (0, 1] or gamma outside [0, 1].
  monte_carlo_prediction(std::size_t states, double alpha, double gamma, double initial = 0.0,
                         mc_visits visits = mc_visits::every);

  /// S_t and the reward R_{t+1} that followed it.
  void record(std::size_t s, double reward) { m_episode.push_back({s, reward}); }
  /// Updates V from the recorded episode and forgets it.
  void end_episode();

  const value_table& values() const noexcept { return m_v; }

 private:
  struct step {
    std::size_t state;
    double reward;
  };
  value_table m_v;
  std::vector<step> m_episode;
  std::vector<std::size_t> m_first;  // first time index of each state in the episode
  double m_alpha;
  double m_gamma;
  mc_visits m_visits;
};

}  // namespace gnp::rl

#pragma once
// The random walk of Example 6.2 (Sutton and Barto, 2nd ed.): non-terminal states 0..n-1
// (A..E for n = 5) in a row between two terminals; every step moves left or right with
// probability 1/2; the episode starts in the centre; the reward is +1 on stepping off the right
// end and 0 otherwise. With gamma = 1 the true value of state i is (i + 1) / (n + 1): 1/6..5/6.
//
// There is a single (ignored) action, so control learners can run on it too.

#include <cstddef>
#include <vector>

#include "core/rng.hpp"
#include "rl/environments/environment.hpp"

namespace gnp::rl {

class random_walk {
 public:
  /// `states` non-terminal states, odd and >= 1 so there is a centre; throws
  /// std::invalid_argument otherwise.
  explicit random_walk(std::size_t states = 5);

  std::size_t states() const noexcept { return m_states; }
  std::size_t actions() const noexcept { return 1; }
  std::size_t start() const noexcept { return m_states / 2; }

  /// One uniform draw decides the direction (left when < 0.5).
  step_result step(std::size_t s, rng& r) const noexcept {
    const bool left = r.uniform() < 0.5;
    if (left) return s == 0 ? step_result{0, 0.0, true} : step_result{s - 1, 0.0, false};
    return s + 1 == m_states ? step_result{0, 1.0, true} : step_result{s + 1, 0.0, false};
  }
  step_result step(std::size_t s, std::size_t /*action*/, rng& r) const noexcept {
    return step(s, r);
  }

  /// The true values under gamma = 1.
  std::vector<double> true_values() const;

 private:
  std::size_t m_states;
};

}  // namespace gnp::rl

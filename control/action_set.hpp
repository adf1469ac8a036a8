#pragma once
// The candidate actions of a Fuzzy-RL controller, listed in its FLL file as output variables
// with Constant terms:
//
//   OutputVariable: steering          (required) heading change per control step, degrees
//     term: L2 Constant 20.000
//   OutputVariable: speed             (optional) forward speed, m/s
//     term: SLOW Constant 0.300
//
// The actions are every (steering, speed) pair, numbered with steering varying fastest:
// action j = speed_index * steering_count + steering_index. Without a `speed` output every
// action drives at the controller's fixed speed.

#include <cstddef>
#include <string>
#include <vector>

#include "fuzzy/system.hpp"

namespace gnp::control {

struct action_set {
  std::vector<double> steering_deg;
  std::vector<double> speed_mps;  ///< empty: the controller's fixed speed
  std::vector<std::string> steering_names;
  std::vector<std::string> speed_names;

  std::size_t size() const noexcept {
    return steering_deg.size() * (speed_mps.empty() ? 1 : speed_mps.size());
  }
  bool has_speed() const noexcept { return !speed_mps.empty(); }
  double steering(std::size_t action) const noexcept {
    return steering_deg[action % steering_deg.size()];
  }
  /// The speed of `action`, or `fixed_mps` when the set has no speeds.
  double speed(std::size_t action, double fixed_mps) const noexcept {
    return speed_mps.empty() ? fixed_mps : speed_mps[action / steering_deg.size()];
  }
  /// `steering PL2` or `steering PL2, speed SLOW`.
  std::string name(std::size_t action) const;

  /// Reads the `steering` and `speed` outputs of `s`. Throws `gnp::input_error` at `where` for a
  /// missing `steering` output, an output without terms, a term that is not Constant, or another
  /// output.
  static action_set parse(const fuzzy::system& s, const std::string& where);
};

}  // namespace gnp::control

#pragma once
// The fuzzy partition of a Fuzzy-RL controller's state: the input variables of an FLL file,
// bound to sensors by name (sensor_input.hpp), and the grid of rules made of one term of every
// input.
//
// With inputs 0..n-1 having t_0 .. t_{n-1} terms there are t_0 x ... x t_{n-1} rules, numbered
// row-major (the last input varies fastest): rule (k_0, ..., k_{n-1}) is
//   if input_0 is term k_0 and ... and input_{n-1} is term k_{n-1}.
// Its firing strength is the product of the memberships of the (range-clamped) input values, so
// with a partition of unity on every input the strengths sum to 1. The terms must cover each
// input's range: every value in it has a positive membership in at least one term (checked at
// construction), so some rule always fires.
//
// The winning rule (for RL with fuzzified input, method 2a) is the rule of each input's
// highest-membership term, the first term on a tie.
//
// Not thread-safe (it keeps its membership buffer); copies are independent. No call allocates
// (a copy may in its first calls, until its buffers have grown to their size).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "control/sensor_input.hpp"
#include "fuzzy/system.hpp"
#include "fuzzy/term.hpp"
#include "sim/observation.hpp"

namespace gnp::control {

class fuzzy_partition {
 public:
  /// Binds the inputs of `s`. Throws `gnp::input_error` at `where` (the file) for an input that
  /// is not a sensor, an input without terms, terms that leave part of the range uncovered, or
  /// more than 100000 rules.
  fuzzy_partition(const fuzzy::system& s, const std::string& where);

  std::size_t inputs() const noexcept { return m_inputs.size(); }
  std::size_t terms(std::size_t input) const noexcept { return m_inputs[input].terms.size(); }
  std::size_t rules() const noexcept { return m_rules; }
  sensor input_sensor(std::size_t input) const noexcept { return m_inputs[input].bound; }

  /// The firing strength of every rule for `obs` into `out` (size rules()).
  void firing(const sim::observation& obs, std::span<double> out) noexcept;
  /// The rules with a positive strength in the last `firing`, ascending; valid until the next.
  std::span<const std::size_t> active() const noexcept { return m_active; }
  /// The rule of every input's winning term for `obs`.
  std::size_t winner(const sim::observation& obs) noexcept;

  /// `ball_angle is NL and ball_distance is N` for a rule, for tables and docs.
  std::string rule_name(std::size_t rule) const;

 private:
  struct inline_term {
    enum kind_t { other, triangle, trapezoid } kind;
    double p[4];
    double height;
  };
  struct input {
    sensor bound;
    double minimum, maximum;
    std::vector<fuzzy::term> terms;
    std::vector<inline_term> inlined;  ///< the same terms, for membership without a call
  };
  void memberships(std::size_t i, const sim::observation& obs) noexcept;

  std::vector<input> m_inputs;
  std::vector<std::size_t> m_first;  ///< offset of input i's memberships in m_mu
  std::vector<double> m_mu;
  std::vector<std::size_t> m_active, m_next_active;  ///< capacity rules(): no call allocates
  std::vector<double> m_strength, m_next_strength;
  std::size_t m_rules = 1;
};

}  // namespace gnp::control

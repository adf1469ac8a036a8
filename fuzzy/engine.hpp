#pragma once
// The interpreted inference engine: fuzzylite 6's `Engine::process()`, step for step.
//
//   gnp::fuzzy::engine e(gnp::fuzzy::load_system("configs/fuzzy/ballpursuit.fll"));
//   e.set_input(0, 35.0);          // or e.set_input("angle", 35.0)
//   e.set_input(1, 120.0);
//   e.process();
//   double steering = e.output(0);  // NaN (the default) when no rule fires
//
// process() clears the outputs' activations, activates every enabled rule block in order (each
// rule computes weight x degree of its condition with the block's conjunction and disjunction and,
// when it exceeds 1e-6, adds its conclusions with the block's implication to their outputs), then
// defuzzifies every enabled output. An output with no activation takes its default value, or its
// previous finite value when lock-previous is set. Values of disabled outputs are left as they
// were. The engine keeps state between calls only through those previous values; restart() clears
// it.
//
// An `engine` allocates nothing per call once the first calls have grown its buffers. For the hot
// path use `compiled_engine`, which gives the same outputs faster.

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "fuzzy/system.hpp"

namespace gnp::fuzzy {

class engine {
 public:
  /// Validates `s` (see validate()) and keeps its own copy. Throws `input_error`.
  explicit engine(system s);

  const fuzzy::system& definition() const noexcept { return m_system; }

  std::size_t input_count() const noexcept { return m_inputs.size(); }
  std::size_t output_count() const noexcept { return m_outputs.size(); }
  /// Index of a variable by name; throws `input_error` ("no input variable 'x'; known: a, b").
  std::size_t input_index(std::string_view name) const;
  std::size_t output_index(std::string_view name) const;

  /// Sets an input (clipped to its range when lock-range is set). NaN is allowed: no rule on it
  /// fires. `i` must be < input_count().
  void set_input(std::size_t i, double value) noexcept;
  void set_input(std::string_view name, double value) { set_input(input_index(name), value); }
  double input(std::size_t i) const noexcept { return m_inputs[i]; }
  std::span<const double> inputs() const noexcept { return m_inputs; }

  void process();

  double output(std::size_t i) const noexcept { return m_outputs[i].value; }
  double output(std::string_view name) const { return output(output_index(name)); }

  /// Inputs and outputs back to NaN, previous values forgotten (fuzzylite's `Engine::restart`).
  void restart() noexcept;

  /// The activated terms of output `i` after process(), in rule order: (term index, degree).
  struct activation {
    std::size_t term;
    double degree;
    std::optional<t_norm> implication;
  };
  std::span<const activation> activations(std::size_t i) const noexcept {
    return m_outputs[i].activated;
  }

 private:
  struct output_state {
    double value;
    double previous;
    std::vector<activation> activated;
  };
  double condition_degree(const rule& r, const rule_block& b);
  double activation_degree(std::size_t output, std::size_t term) const noexcept;
  void defuzzify(std::size_t i);

  fuzzy::system m_system;
  std::vector<double> m_inputs;
  std::vector<output_state> m_outputs;
  /// The outputs' current values side by side, as Function terms read them.
  std::vector<double> m_output_values;
  std::vector<double> m_stack;
};

}  // namespace gnp::fuzzy

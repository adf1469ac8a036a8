#pragma once
// The hot path: a system compiled to flat arrays, giving the same outputs as `engine` (and so as
// fuzzylite) with no allocation and no virtual call per evaluation.
//
//   const gnp::fuzzy::compiled_engine fast(gnp::fuzzy::load_system("ballpursuit.fll"));
//   gnp::fuzzy::compiled_engine::state st = fast.make_state();   // per thread / per robot
//   double in[2] = {35.0, 120.0}, out[1];
//   fast.process(st, in, out);   // out[0] is the steering
//
// The compiled engine is immutable and can be shared between threads; everything that changes
// per call (activations, previous values for lock-previous) lives in a `state`, which is cheap to
// make and copy. For an integral defuzzifier the membership of every output term is sampled at
// the defuzzifier's sample points once, when compiling; a call then folds only the activated
// terms over those samples, and for the common Minimum implication with Maximum aggregation it
// merges activations of the same term and scans only the samples inside the activated terms.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fuzzy/system.hpp"

namespace gnp::fuzzy {

class compiled_engine {
 public:
  /// Per-caller mutable data. Make it with make_state(); reset it with restart().
  struct state {
    std::vector<double> inputs;                  ///< clipped input values
    std::vector<double> memberships;             ///< degree of every input term
    std::vector<double> outputs;                 ///< last value of every output
    std::vector<double> previous;                ///< previous finite value (lock-previous)
    std::vector<double> stack;                   ///< condition evaluation
    std::vector<std::uint32_t> activated_count;  ///< per output
    std::vector<std::uint32_t> activated_term;   ///< per output, `max_activations` slots
    std::vector<double> activated_degree;
    std::vector<std::uint8_t> activated_implication;
    std::vector<double> samples;      ///< aggregated membership at the sample points
    std::vector<double> term_degree;  ///< per output term, merged max-min activations

    /// Forgets previous values (fuzzylite's `Engine::restart`).
    void restart() noexcept;
  };

  /// Compiles a system (validated first; throws `input_error`).
  explicit compiled_engine(const fuzzy::system& s);

  std::size_t input_count() const noexcept { return m_inputs.size(); }
  std::size_t output_count() const noexcept { return m_outputs.size(); }
  const fuzzy::system& definition() const noexcept { return m_system; }

  state make_state() const;

  /// One inference: `inputs` has input_count() values, `outputs` receives output_count().
  /// Same semantics as engine::set_input for every input followed by engine::process.
  void process(state& st, const double* inputs, double* outputs) const noexcept;
  void process(state& st, std::span<const double> inputs,
               std::span<double> outputs) const noexcept {
    process(st, inputs.data(), outputs.data());
  }

 private:
  struct input_info {
    double minimum, maximum;
    bool lock_range, enabled;
    std::uint32_t first_term, term_count;
  };
  struct op {  // one postfix step of a condition
    enum kind_t : std::uint8_t { input_term, output_term, any, and_op, or_op } kind;
    std::uint8_t hedge_count;
    std::uint32_t first_hedge;
    std::uint32_t index;   ///< input term slot, or output term slot
    std::uint32_t output;  ///< output index, for output_term
  };
  struct conclusion {
    std::uint32_t output, term;  ///< term is the index within the output
    std::uint32_t first_hedge;
    std::uint8_t hedge_count;
  };
  struct rule_info {
    double weight;
    std::uint32_t first_op, op_count;
    std::uint32_t first_conclusion, conclusion_count;
    std::uint32_t block;
    /// Fast form for a condition `a and b and ...` of input propositions without hedges:
    /// the input term slots (fold with the conjunction); empty otherwise.
    std::uint32_t first_simple, simple_count;
    bool simple;
  };
  struct block_info {
    std::int8_t conjunction, disjunction, implication;  ///< -1 for none
    bool enabled;
    std::uint32_t first_rule, rule_count;
  };
  struct output_info {
    double minimum, maximum;
    bool lock_range, enabled, lock_previous;
    double default_value;
    std::int8_t aggregation;  ///< -1 for none
    bool has_defuzzifier;
    defuzzifier defuzz;
    std::uint32_t first_term, term_count;
    std::uint32_t first_activation, max_activations;  ///< slots in the state
    std::uint32_t first_sample;  ///< offset of this output's sample table in m_table
    std::uint32_t sample_count;  ///< resolution (integral defuzzifiers)
    bool max_min;                ///< Maximum aggregation and only Minimum implications
  };

  double condition(state& st, const rule_info& r, const block_info& b) const noexcept;
  double activation_degree(const state& st, std::uint32_t output,
                           std::uint32_t term) const noexcept;
  double defuzzify(state& st, std::uint32_t o) const noexcept;

  fuzzy::system m_system;
  std::vector<input_info> m_inputs;
  std::vector<term> m_input_terms;   ///< all input terms, flattened
  std::vector<term> m_output_terms;  ///< all output terms, flattened
  std::vector<hedge> m_hedges;
  std::vector<op> m_ops;
  std::vector<std::uint32_t> m_simple;
  std::vector<conclusion> m_conclusions;
  std::vector<rule_info> m_rules;
  std::vector<block_info> m_blocks;
  std::vector<output_info> m_outputs;
  /// Per integral output: its sample points, then one row of samples per term (terms that depend
  /// on inputs have a row of NaN and are evaluated per call). Bisector has a second set of rows
  /// at its right-hand sample points.
  std::vector<double> m_table;
  /// Per output term: [first, last) sample indices where its membership is not 0 (max-min path).
  std::vector<std::uint32_t> m_support_begin, m_support_end;
  std::size_t m_max_stack = 0;
};

}  // namespace gnp::fuzzy

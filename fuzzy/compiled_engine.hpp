#pragma once
// The hot path: a system compiled to flat arrays, giving the outputs of `engine` (and so of
// fuzzylite) with no allocation and no virtual call per evaluation. A Maximum-of-Minimum Centroid
// adds its samples in four partial sums instead of in sample order, so it may differ from
// fuzzylite's in the last bits (about 1e-15 of the output range); the order depends only on the
// sample indices, so an input gives the same bits on every call, state, thread and machine.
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
//
// A system of two inputs of Triangles and Trapezoids and one block holding the grid of rules `if x
// is k0 and y is k1` with Minimum (the common shape of hand-written controllers) takes a sparse
// path: each input's range is cut into bins, each with the few consecutive terms whose membership
// can reach the activation threshold there; only those are evaluated, and only the rules of two
// such terms are looked at (a rule with any other term stays below the threshold and cannot fire).
// When that block's rules each conclude one term of the only output, a Maximum-aggregated Centroid
// over sampled terms, with Minimum implication, the firing rules' degrees go straight into the
// per-term clip degrees of the centroid, with no activation recorded in between. Inputs outside
// their range or NaN take the general path.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fuzzy/system.hpp"

namespace gnp::fuzzy {

class compiled_engine {
 public:
  /// Per-caller mutable data: make it with make_state(); it allocates nothing afterwards.
  struct state {
    std::vector<double> inputs;        ///< input values after lock-range
    std::vector<double> memberships;   ///< degree of every input term
    std::vector<double> outputs;       ///< current value of every output
    std::vector<double> previous;      ///< previous finite value of every output (lock-previous)
    std::vector<double> stack;         ///< condition evaluation
    std::vector<double> degrees;       ///< rule degrees of the current block
    std::vector<std::uint32_t> fired;  ///< rules of the current block that fire
    std::vector<std::uint32_t> activated_count;      ///< per output
    std::vector<std::uint32_t> activated_term;       ///< per output, in its activation slots
    std::vector<double> activated_degree;            ///< same slots
    std::vector<std::int8_t> activated_implication;  ///< same slots; -1 for none
    std::vector<double> merged;                      ///< per output term (max-min path)
    std::vector<double> samples;                     ///< aggregated membership, left samples
    std::vector<double> samples_right;               ///< Bisector's right-hand samples

    /// Forgets outputs and previous values (fuzzylite's `Engine::restart`).
    void restart() noexcept;
  };

  /// Compiles a system (validated first; throws `input_error`).
  explicit compiled_engine(const fuzzy::system& s);

  std::size_t input_count() const noexcept { return m_inputs.size(); }
  std::size_t output_count() const noexcept { return m_outputs.size(); }
  const fuzzy::system& definition() const noexcept { return m_system; }

  state make_state() const;

  /// One inference: `inputs` has input_count() values, `outputs` receives output_count(). The
  /// same as engine::set_input for every input followed by engine::process and engine::output.
  void process(state& st, const double* inputs, double* outputs) const noexcept;
  void process(state& st, std::span<const double> inputs,
               std::span<double> outputs) const noexcept {
    process(st, inputs.data(), outputs.data());
  }

 private:
  static constexpr std::uint32_t max_window = 4;  ///< sparse path: terms per input and bin
  static constexpr std::uint32_t max_fused = 16;  ///< activated terms folded in one pass
  struct input_info {
    double minimum, maximum;
    bool lock_range;
  };
  struct input_term {
    std::uint32_t variable;
    bool enabled;
    term_kind kind;
    double p[4];  ///< Triangle and Trapezoid vertices, evaluated inline
    double height;
  };
  struct op {  ///< one postfix step of a condition
    enum kind_t : std::uint8_t { input_term, output_term, any, zero, and_op, or_op } kind;
    std::uint8_t hedge_count;
    std::uint32_t first_hedge;
    std::uint32_t index;   ///< input term slot, or output term index
    std::uint32_t output;  ///< for output_term
  };
  struct conclusion {
    std::uint32_t output, term;
    std::uint32_t first_hedge, hedge_count;
  };
  struct rule_info {
    double weight;
    std::uint32_t first_op, op_count;
    std::uint32_t first_conclusion, conclusion_count;
    /// A condition `p1 and p2 and ...` (or only `or`) over input propositions without hedges is
    /// folded directly over these input term slots.
    std::uint32_t first_slot, slot_count;
    std::int8_t simple;  ///< 0: general, 1: and-chain or single, 2: or-chain
  };
  struct block_info {
    std::int8_t conjunction, disjunction, implication;  ///< -1 for none
    bool reads_outputs;  ///< a condition names an output: rules must run one after the other
    std::uint32_t first_rule, rule_count;
    /// Every rule is `p1 and ... and pk` over input terms with Minimum: the rules' slots as a
    /// dense rule_count x arity matrix (short chains padded by repeating their first slot).
    std::uint32_t dense_arity;  ///< 0 when the block is not dense
    std::uint32_t first_dense;
    /// Dense pairs with weights >= 0: the rules grouped by their first slot, so that only rules
    /// whose first proposition holds are looked at (m_by_first_offset, one entry per input term
    /// slot plus one, into m_by_first). -1 when not available.
    std::int64_t first_offset;
  };
  struct output_info {
    double minimum, maximum;
    bool lock_range, enabled, lock_previous, integral;
    double default_value;
    std::int8_t aggregation;  ///< -1 for none
    defuzzifier defuzz;
    std::uint32_t first_term, term_count;
    std::uint32_t first_activation;
    std::uint32_t first_x;      ///< sample points in m_table (integral)
    std::uint32_t stride;       ///< resolution rounded up, the rest zeros: the size of a row
    std::uint32_t first_row;    ///< term rows in m_table, term_count x stride
    std::uint32_t first_right;  ///< Bisector: right-hand x then term rows
    bool max_min_possible;      ///< Maximum aggregation, sampled terms only, Centroid
  };

  /// Sparse path: one input's range in equal bins, each with the window of consecutive terms
  /// outside which no term can make a rule fire in that bin.
  struct input_bins {
    double lo, hi, inv_width;
    std::uint32_t count;  ///< bins
    std::uint32_t first;  ///< into m_bin_first
  };

  void compile_sparse();
  bool sparse_memberships(const state& st, std::uint32_t* first, std::uint32_t* window,
                          double (*mu)[max_window]) const noexcept;
  bool sparse_rules(state& st) const noexcept;
  bool grid_process(state& st, double* outputs) const noexcept;
  void general_rules(state& st) const noexcept;
  double condition(state& st, const rule_info& r, const block_info& b) const noexcept;
  void emit(state& st, const block_info& b, std::uint32_t rule_in_block,
            double degree) const noexcept;
  double activation_degree(const state& st, std::uint32_t output,
                           std::uint32_t term) const noexcept;
  double defuzzify(state& st, std::uint32_t o) const noexcept;
  double settle(state& st, std::uint32_t o, bool activated, double result) const noexcept;
  /// Widens [lo, hi) to the samples where output term `term` (flattened) is above 0.
  void widen_to_support(std::uint32_t term, std::uint32_t& lo, std::uint32_t& hi) const noexcept {
    const std::uint32_t b = m_support_begin[term], e = m_support_end[term];
    if (b < e) {
      lo = b < lo ? b : lo;
      hi = e > hi ? e : hi;
    }
  }
  double clipped_centroid(const output_info& info, const std::uint32_t* order,
                          const double* clip_at, std::uint32_t distinct, std::uint32_t lo,
                          std::uint32_t hi) const noexcept;
  double integral(state& st, const output_info& info, std::uint32_t o) const noexcept;
  double weighted(const state& st, const output_info& info, std::uint32_t o) const noexcept;

  fuzzy::system m_system;
  std::vector<input_info> m_inputs;
  std::vector<input_term> m_input_terms;  ///< all input terms, flattened
  std::vector<term> m_input_term_full;    ///< the same terms, for the kinds not inlined
  std::vector<term> m_output_terms;       ///< all output terms, flattened
  std::vector<hedge> m_hedges;
  std::vector<op> m_ops;
  std::vector<std::uint32_t> m_slots;
  std::vector<std::uint32_t> m_dense;  ///< dense slot matrices of the dense blocks
  std::vector<double> m_dense_weight;  ///< their rule weights
  std::vector<std::uint32_t> m_by_first_offset;
  std::vector<std::uint32_t> m_by_first;
  std::vector<conclusion> m_conclusions;
  std::vector<rule_info> m_rules;
  std::vector<block_info> m_blocks;
  std::vector<output_info> m_outputs;
  std::vector<double> m_table;  ///< sample points and sampled term memberships
  /// Per output term: [begin, end) sample indices where its membership is > 0.
  std::vector<std::uint32_t> m_support_begin, m_support_end;
  bool m_sparse = false;
  std::vector<input_bins> m_bins;          ///< per input
  std::vector<std::uint32_t> m_bin_first;  ///< per bin: the first term of its window
  std::vector<std::uint32_t> m_bin_width;  ///< per bin: the terms in its window
  std::uint32_t m_bins_split = 0;          ///< input 1's first term slot
  std::uint32_t m_bins_terms1 = 0;         ///< input 1's terms
  bool m_grid = false;                     ///< sparse, and the grid path applies
  std::vector<std::uint32_t> m_grid_term;  ///< per rule: the output term it concludes
  std::size_t m_activation_slots = 0;
  std::size_t m_max_resolution = 0;
  std::size_t m_max_stack = 1;
  std::size_t m_max_block_rules = 0;
};

}  // namespace gnp::fuzzy

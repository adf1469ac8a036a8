#pragma once
// Eligibility traces over the flat indices of a table (value_table states, q_table (s, a)
// pairs, fuzzy rule-action pairs), for the backward view of TD(lambda), Sarsa(lambda),
// Watkins's Q(lambda) and fuzzy Q-learning.
//
// A visit to index i sets
//   accumulating:  e[i] <- e[i] + w
//   replacing:     e[i] <- w
// (w = 1 for tabular learners, the rule's firing strength for fuzzy Q-learning). `apply` does
// the textbook's sweep "for all i: v[i] += step * e[i]; e[i] *= decay" (step = alpha * delta,
// decay = gamma * lambda) over the indices whose trace is non-zero only, so a step costs the
// number of live traces, not the table size. A trace that decays below `cutoff` is dropped (set
// to 0); cutoff 0 keeps every trace until `clear`.
//
// Capacity is reserved at construction: no call allocates afterwards.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace gnp::rl {

enum class trace_kind { accumulating, replacing };

std::string to_string(trace_kind k);
/// "accumulating" or "replacing"; throws gnp::input_error at `path` for anything else.
trace_kind parse_trace_kind(const std::string& s, const std::string& path);

class eligibility_traces {
 public:
  eligibility_traces() = default;
  /// Throws std::invalid_argument for a negative or non-finite cutoff.
  explicit eligibility_traces(std::size_t size, trace_kind kind = trace_kind::accumulating,
                              double cutoff = 1e-12);
  /// A copy reserves the full capacity too, so that copies (clones of a learning controller or
  /// program) do not allocate when they learn.
  eligibility_traces(const eligibility_traces& other);
  eligibility_traces& operator=(const eligibility_traces& other);
  eligibility_traces(eligibility_traces&&) noexcept = default;
  eligibility_traces& operator=(eligibility_traces&&) noexcept = default;
  ~eligibility_traces() = default;

  void visit(std::size_t i, double w = 1.0) noexcept {
    if (!m_live[i]) {
      m_live[i] = 1;
      m_active.push_back(static_cast<std::uint32_t>(i));
      m_e[i] = w;
      return;
    }
    m_e[i] = m_kind == trace_kind::accumulating ? m_e[i] + w : w;
  }
  /// Sets the trace of index i to 0 (it stays listed until the next `apply` or `clear`).
  void zero(std::size_t i) noexcept { m_e[i] = 0.0; }

  /// values[i] += step * e[i] for every live i, then e[i] *= decay.
  void apply(std::span<double> values, double step, double decay) noexcept;
  /// values[i] += step * e[i] only (no decay).
  void add_to(std::span<double> values, double step) const noexcept;
  /// e[i] *= decay for every live i.
  void decay(double decay) noexcept;
  /// All traces to 0: an episode's end, or Watkins's cut after an exploratory action.
  void clear() noexcept;

  double operator[](std::size_t i) const noexcept { return m_e[i]; }
  std::size_t size() const noexcept { return m_e.size(); }
  /// The number of indices with a live trace.
  std::size_t live() const noexcept { return m_active.size(); }
  trace_kind kind() const noexcept { return m_kind; }
  double cutoff() const noexcept { return m_cutoff; }

 private:
  std::vector<double> m_e;
  std::vector<std::uint8_t> m_live;
  std::vector<std::uint32_t> m_active;
  trace_kind m_kind = trace_kind::accumulating;
  double m_cutoff = 1e-12;
};

}  // namespace gnp::rl

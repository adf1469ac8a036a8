#include "rl/eligibility_traces.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"

namespace gnp::rl {

std::string to_string(trace_kind k) {
  return k == trace_kind::accumulating ? "accumulating" : "replacing";
}

trace_kind parse_trace_kind(const std::string& s, const std::string& path) {
  if (s == "accumulating") return trace_kind::accumulating;
  if (s == "replacing") return trace_kind::replacing;
  throw input_error(path, "must be accumulating or replacing, got \"" + s + "\"");
}

eligibility_traces::eligibility_traces(std::size_t size, trace_kind kind, double cutoff)
    : m_e(size, 0.0), m_live(size, 0), m_kind(kind), m_cutoff(cutoff) {
  if (!std::isfinite(cutoff) || cutoff < 0)
    throw std::invalid_argument("eligibility_traces: cutoff must be finite and >= 0");
  if (size > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("eligibility_traces: table too large");
  m_active.reserve(size);
}

eligibility_traces::eligibility_traces(const eligibility_traces& other)
    : m_e(other.m_e), m_live(other.m_live), m_kind(other.m_kind), m_cutoff(other.m_cutoff) {
  m_active.reserve(m_e.size());
  m_active.assign(other.m_active.begin(), other.m_active.end());
}

eligibility_traces& eligibility_traces::operator=(const eligibility_traces& other) {
  if (this != &other) {
    eligibility_traces copy(other);
    *this = std::move(copy);
  }
  return *this;
}

void eligibility_traces::apply(std::span<double> values, double step, double decay) noexcept {
  // Swap-and-pop removal keeps the sweep linear in the live traces; each index's update is
  // independent of the others, so the visiting order cannot change a result.
  std::size_t k = 0;
  while (k < m_active.size()) {
    const std::uint32_t i = m_active[k];
    values[i] += step * m_e[i];
    m_e[i] *= decay;
    if (std::abs(m_e[i]) <= m_cutoff) {
      m_e[i] = 0.0;
      m_live[i] = 0;
      m_active[k] = m_active.back();
      m_active.pop_back();
    } else {
      ++k;
    }
  }
}

void eligibility_traces::add_to(std::span<double> values, double step) const noexcept {
  for (const std::uint32_t i : m_active)
    values[i] += step * m_e[i];
}

void eligibility_traces::decay(double decay) noexcept {
  std::size_t k = 0;
  while (k < m_active.size()) {
    const std::uint32_t i = m_active[k];
    m_e[i] *= decay;
    if (std::abs(m_e[i]) <= m_cutoff) {
      m_e[i] = 0.0;
      m_live[i] = 0;
      m_active[k] = m_active.back();
      m_active.pop_back();
    } else {
      ++k;
    }
  }
}

void eligibility_traces::clear() noexcept {
  for (const std::uint32_t i : m_active) {
    m_e[i] = 0.0;
    m_live[i] = 0;
  }
  m_active.clear();
}

}  // namespace gnp::rl

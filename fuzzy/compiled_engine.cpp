#include "fuzzy/compiled_engine.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace gnp::fuzzy {

namespace {

template <class E>
std::int8_t code(const std::optional<E>& e) {
  return e ? static_cast<std::int8_t>(*e) : std::int8_t{-1};
}

// Triangle exactly as term::membership computes it, inlined for input fuzzification.
inline double triangle(const double* p, double h, double x) {
  if (std::isnan(x)) return nan;
  const double a = p[0], b = p[1], c = p[2];
  if (is_lt(x, a) || is_gt(x, c)) return h * 0.0;
  if (is_eq(x, b)) return h * 1.0;
  if (is_lt(x, b)) {
    if (a == -inf) return h * 1.0;
    return h * (x - a) / (b - a);
  }
  if (c == inf) return h * 1.0;
  return h * (c - x) / (c - b);
}

// The same value for a finite x and finite vertices, without a branch: both slopes' operands
// are formed and one is chosen, so the result is that of the branch `triangle` takes.
inline double finite_triangle(const double* p, double h, double x) {
  const double a = p[0], b = p[1], c = p[2];
  const bool outside = is_lt(x, a) || is_gt(x, c);
  const bool peak = is_eq(x, b);
  const bool left = is_lt(x, b);
  const double num = left ? x - a : c - x;
  const double den = left ? b - a : c - b;
  const double slope = h * num / den;
  return outside ? h * 0.0 : (peak ? h * 1.0 : slope);
}

// Trapezoid as term::membership computes it, for a finite x and finite vertices.
inline double finite_trapezoid(const double* p, double h, double x) {
  const double a = p[0], b = p[1], c = p[2], d = p[3];
  if (is_lt(x, a) || is_gt(x, d)) return h * 0.0;
  if (is_lt(x, b)) return h * nan_min(1.0, (x - a) / (b - a));
  if (is_le(x, c)) return h * 1.0;
  if (is_lt(x, d)) return h * (d - x) / (d - c);
  return h * 0.0;
}

inline double fast_max(double a, double b) {
  return a > b ? a : b;
}
inline double fast_min(double a, double b) {
  return a < b ? a : b;
}

// The centroid's sums run in `lanes` partial sums, sample i going to lane i % lanes, added in a
// fixed tree at the end: in sample order each addition would wait for the one before (the
// latency of an addition per sample), while independent lanes overlap and vectorise. The order
// depends only on the sample indices, never on where the data lies in memory or on the machine,
// so an input gives the same bits on every call; it differs from fuzzylite's in-order sums in
// the last bits only.
constexpr std::uint32_t lanes = 4;

constexpr std::uint32_t round_up_to_lanes(std::uint32_t n) {
  return (n + lanes - 1) / lanes * lanes;
}

// Centroid of max_k min(rows[k][i], clip_at[k]) over the samples [lo, hi), widened to whole
// groups of lanes: the samples added outside [lo, hi) are 0 (outside every activated term's
// support, or the rows' zero padding), and adding a 0 leaves a sum as it was. K terms, or
// `used` of them when given. With SSE2 (every x86-64) two lanes go in a register; the portable
// loop does the same operations in the same order, so both give the same bits (minpd and maxpd
// are fast_min and fast_max lane by lane).
template <std::uint32_t K>
double fused_centroid(const double* const* rows, const double* clip_at, const double* xs,
                      std::uint32_t lo, std::uint32_t hi, std::uint32_t used = K) {
  static_assert(lanes == 4);
  const std::uint32_t end = round_up_to_lanes(hi);
#if defined(__SSE2__)
  __m128d clip[K];
  for (std::uint32_t k = 0; k < K; ++k)
    clip[k] = _mm_set1_pd(k < used ? clip_at[k] : 0.0);
  __m128d area01 = _mm_setzero_pd(), area23 = _mm_setzero_pd();
  __m128d x01 = _mm_setzero_pd(), x23 = _mm_setzero_pd();
  for (std::uint32_t i = lo / lanes * lanes; i < end; i += lanes) {
    __m128d m01 = _mm_setzero_pd(), m23 = _mm_setzero_pd();
    for (std::uint32_t k = 0; k < K; ++k) {
      if (k >= used) break;
      m01 = _mm_max_pd(m01, _mm_min_pd(_mm_loadu_pd(rows[k] + i), clip[k]));
      m23 = _mm_max_pd(m23, _mm_min_pd(_mm_loadu_pd(rows[k] + i + 2), clip[k]));
    }
    x01 = _mm_add_pd(x01, _mm_mul_pd(m01, _mm_loadu_pd(xs + i)));
    x23 = _mm_add_pd(x23, _mm_mul_pd(m23, _mm_loadu_pd(xs + i + 2)));
    area01 = _mm_add_pd(area01, m01);
    area23 = _mm_add_pd(area23, m23);
  }
  // Lanes (0 + 2) and (1 + 3), then the two.
  const __m128d x = _mm_add_pd(x01, x23);
  const __m128d a = _mm_add_pd(area01, area23);
  return (_mm_cvtsd_f64(x) + _mm_cvtsd_f64(_mm_unpackhi_pd(x, x))) /
         (_mm_cvtsd_f64(a) + _mm_cvtsd_f64(_mm_unpackhi_pd(a, a)));
#else
  double area[lanes] = {};
  double xcentroid[lanes] = {};
  for (std::uint32_t i = lo / lanes * lanes; i < end; i += lanes) {
    for (std::uint32_t l = 0; l < lanes; ++l) {
      double m = 0.0;
      for (std::uint32_t k = 0; k < K && k < used; ++k)
        m = fast_max(m, fast_min(rows[k][i + l], clip_at[k]));
      xcentroid[l] += m * xs[i + l];
      area[l] += m;
    }
  }
  return ((xcentroid[0] + xcentroid[2]) + (xcentroid[1] + xcentroid[3])) /
         ((area[0] + area[2]) + (area[1] + area[3]));
#endif
}

}  // namespace

void compiled_engine::state::restart() noexcept {
  std::fill(inputs.begin(), inputs.end(), nan);
  std::fill(outputs.begin(), outputs.end(), nan);
  std::fill(previous.begin(), previous.end(), nan);
  std::fill(activated_count.begin(), activated_count.end(), 0u);
}

compiled_engine::compiled_engine(const fuzzy::system& s) : m_system(s) {
  validate(m_system);
  std::vector<std::uint32_t> input_first;
  for (std::size_t i = 0; i < m_system.inputs.size(); ++i) {
    const input_variable& v = m_system.inputs[i];
    m_inputs.push_back({v.minimum, v.maximum, v.lock_range});
    input_first.push_back(static_cast<std::uint32_t>(m_input_terms.size()));
    for (const term& t : v.terms) {
      input_term it{static_cast<std::uint32_t>(i), v.enabled, t.kind(), {0, 0, 0, 0}, t.height()};
      for (std::size_t k = 0; k < t.parameters().size() && k < 4; ++k)
        it.p[k] = t.parameters()[k];
      m_input_terms.push_back(it);
      m_input_term_full.push_back(t);
    }
  }

  std::vector<std::uint32_t> slots_per_output(m_system.outputs.size(), 0);
  for (const rule_block& b : m_system.rule_blocks)
    for (const rule& r : b.rules)
      for (const proposition& c : r.conclusions)
        ++slots_per_output[c.variable];

  for (std::size_t o = 0; o < m_system.outputs.size(); ++o) {
    const output_variable& v = m_system.outputs[o];
    output_info info{};
    info.minimum = v.minimum;
    info.maximum = v.maximum;
    info.lock_range = v.lock_range;
    info.enabled = v.enabled;
    info.lock_previous = v.lock_previous;
    info.integral = v.defuzz->integral();
    info.default_value = v.default_value;
    info.aggregation = code(v.aggregation);
    info.defuzz = *v.defuzz;
    info.first_term = static_cast<std::uint32_t>(m_output_terms.size());
    info.term_count = static_cast<std::uint32_t>(v.terms.size());
    info.first_activation = static_cast<std::uint32_t>(m_activation_slots);
    m_activation_slots += slots_per_output[o];
    for (const term& t : v.terms)
      m_output_terms.push_back(t);
    m_support_begin.resize(m_output_terms.size(), 0);
    m_support_end.resize(m_output_terms.size(), 0);
    if (info.integral) {
      const int n = info.defuzz.resolution;
      // Every row is padded with zeros to whole groups of lanes (see fused_centroid).
      info.stride = round_up_to_lanes(static_cast<std::uint32_t>(n));
      m_max_resolution = std::max(m_max_resolution, static_cast<std::size_t>(info.stride));
      const double dx = (v.maximum - v.minimum) / n;
      bool sampled_only = true;
      auto add_rows = [&](const std::vector<double>& xs, bool record_support) {
        for (std::size_t t = 0; t < v.terms.size(); ++t) {
          const term& term_t = v.terms[t];
          if (term_t.depends_on_inputs()) sampled_only = false;
          std::uint32_t begin = static_cast<std::uint32_t>(n), end = 0;
          for (int i = 0; i < n; ++i) {
            const double y = term_t.depends_on_inputs() ? nan : term_t.membership(xs[i]);
            // A NaN sample counts as 0 in the merged max-min path but not in the general one.
            if (std::isnan(y) && !term_t.depends_on_inputs()) sampled_only = false;
            m_table.push_back(y);
            if (y > 0.0) {
              begin = std::min(begin, static_cast<std::uint32_t>(i));
              end = static_cast<std::uint32_t>(i + 1);
            }
          }
          m_table.resize(m_table.size() + (info.stride - n), 0.0);
          if (record_support) {
            m_support_begin[info.first_term + t] = begin < end ? begin : 0;
            m_support_end[info.first_term + t] = begin < end ? end : 0;
          }
        }
      };
      std::vector<double> xs(info.stride, 0.0);
      for (int i = 0; i < n; ++i)
        xs[i] = v.minimum + (i + 0.5) * dx;
      info.first_x = static_cast<std::uint32_t>(m_table.size());
      m_table.insert(m_table.end(), xs.begin(), xs.end());
      info.first_row = static_cast<std::uint32_t>(m_table.size());
      add_rows(xs, true);
      if (info.defuzz.kind == defuzzifier_kind::bisector) {
        for (int j = 0; j < n; ++j)
          xs[j] = v.maximum - (j + 0.5) * dx;
        info.first_right = static_cast<std::uint32_t>(m_table.size());
        m_table.insert(m_table.end(), xs.begin(), xs.end());
        add_rows(xs, false);
      }
      info.max_min_possible = sampled_only && v.aggregation == s_norm::maximum &&
                              info.defuzz.kind == defuzzifier_kind::centroid &&
                              std::isfinite(v.minimum + v.maximum);
    }
    m_outputs.push_back(info);
  }

  for (const rule_block& b : m_system.rule_blocks) {
    if (!b.enabled) continue;
    block_info bi{code(b.conjunction),
                  code(b.disjunction),
                  code(b.implication),
                  false,
                  static_cast<std::uint32_t>(m_rules.size()),
                  0,
                  0,
                  0,
                  -1};
    m_max_block_rules = std::max(m_max_block_rules, b.rules.size());
    for (const rule& r : b.rules)
      for (const condition_token& t : r.condition)
        if (t.kind == condition_token::type::proposition && t.prop.output) bi.reads_outputs = true;
    for (const rule& r : b.rules) {
      rule_info ri{};
      ri.weight = r.weight;
      ri.first_op = static_cast<std::uint32_t>(m_ops.size());
      std::size_t depth = 0;
      bool simple = true;
      std::int8_t chain = 0;
      for (std::size_t k = 0; k < r.condition.size(); ++k) {
        const condition_token& t = r.condition[k];
        op o{};
        if (t.kind == condition_token::type::and_op || t.kind == condition_token::type::or_op) {
          o.kind = t.kind == condition_token::type::and_op ? op::and_op : op::or_op;
          --depth;
          const std::int8_t c = o.kind == op::and_op ? 1 : 2;
          if (k % 2 != 0 || (chain != 0 && chain != c)) simple = false;
          chain = c;
        } else {
          const proposition& p = t.prop;
          ++depth;
          m_max_stack = std::max(m_max_stack, depth);
          o.first_hedge = static_cast<std::uint32_t>(m_hedges.size());
          const bool any = !p.hedges.empty() && p.hedges.back() == hedge::any;
          const std::size_t h = any ? p.hedges.size() - 1 : p.hedges.size();
          m_hedges.insert(m_hedges.end(), p.hedges.begin(), p.hedges.begin() + h);
          o.hedge_count = static_cast<std::uint8_t>(h);
          const bool enabled =
              p.output ? m_system.outputs[p.variable].enabled : m_system.inputs[p.variable].enabled;
          if (!enabled) {
            o.kind = op::zero;
          } else if (any) {
            o.kind = op::any;
          } else if (p.output) {
            o.kind = op::output_term;
            o.output = static_cast<std::uint32_t>(p.variable);
            o.index = static_cast<std::uint32_t>(p.term);
          } else {
            o.kind = op::input_term;
            o.index = input_first[p.variable] + static_cast<std::uint32_t>(p.term);
          }
          if (o.kind != op::input_term || h != 0 || (k != 0 && k % 2 == 0)) simple = false;
        }
        m_ops.push_back(o);
      }
      ri.op_count = static_cast<std::uint32_t>(m_ops.size()) - ri.first_op;
      if (simple) {
        ri.first_slot = static_cast<std::uint32_t>(m_slots.size());
        for (std::uint32_t k = 0; k < ri.op_count; ++k) {
          const op& o = m_ops[ri.first_op + k];
          if (o.kind == op::input_term) m_slots.push_back(o.index);
        }
        ri.slot_count = static_cast<std::uint32_t>(m_slots.size()) - ri.first_slot;
        ri.simple = chain == 2 ? 2 : 1;
      }
      ri.first_conclusion = static_cast<std::uint32_t>(m_conclusions.size());
      for (const proposition& c : r.conclusions) {
        if (!m_system.outputs[c.variable].enabled) continue;
        conclusion cc{static_cast<std::uint32_t>(c.variable), static_cast<std::uint32_t>(c.term),
                      static_cast<std::uint32_t>(m_hedges.size()),
                      static_cast<std::uint32_t>(c.hedges.size())};
        m_hedges.insert(m_hedges.end(), c.hedges.begin(), c.hedges.end());
        m_conclusions.push_back(cc);
      }
      ri.conclusion_count = static_cast<std::uint32_t>(m_conclusions.size()) - ri.first_conclusion;
      m_rules.push_back(ri);
    }
    bi.rule_count = static_cast<std::uint32_t>(m_rules.size()) - bi.first_rule;
    bool dense = b.conjunction == t_norm::minimum && bi.rule_count > 0;
    std::uint32_t arity = 0;
    for (std::uint32_t k = 0; k < bi.rule_count && dense; ++k) {
      const rule_info& r = m_rules[bi.first_rule + k];
      dense = r.simple == 1;
      arity = std::max(arity, r.slot_count);
    }
    if (dense) {
      bi.dense_arity = arity;
      bi.first_dense = static_cast<std::uint32_t>(m_dense.size());
      for (std::uint32_t k = 0; k < bi.rule_count; ++k) {
        const rule_info& r = m_rules[bi.first_rule + k];
        for (std::uint32_t a = 0; a < arity; ++a)
          m_dense.push_back(m_slots[r.first_slot + (a < r.slot_count ? a : 0)]);
        m_dense_weight.push_back(r.weight);
      }
      bool nonnegative = true;
      for (std::uint32_t k = 0; k < bi.rule_count; ++k)
        nonnegative = nonnegative && m_rules[bi.first_rule + k].weight >= 0.0;
      if (arity == 2 && nonnegative) {
        const std::size_t slots_n = m_input_terms.size();
        bi.first_offset = static_cast<std::int64_t>(m_by_first_offset.size());
        for (std::size_t slot = 0; slot < slots_n; ++slot) {
          m_by_first_offset.push_back(static_cast<std::uint32_t>(m_by_first.size()));
          for (std::uint32_t k = 0; k < bi.rule_count; ++k)
            if (m_dense[bi.first_dense + 2 * k] == slot) m_by_first.push_back(k);
        }
        m_by_first_offset.push_back(static_cast<std::uint32_t>(m_by_first.size()));
      }
    }
    m_blocks.push_back(bi);
  }
  compile_sparse();
}

void compiled_engine::compile_sparse() {
  if (m_blocks.size() != 1 || m_inputs.size() != 2) return;
  const block_info& b = m_blocks[0];
  if (b.dense_arity != 2 || b.first_offset < 0 || b.reads_outputs) return;
  for (std::size_t i = 0; i < 2; ++i)
    if (!std::isfinite(m_inputs[i].minimum) || !std::isfinite(m_inputs[i].maximum) ||
        !(m_inputs[i].minimum < m_inputs[i].maximum) || !m_system.inputs[i].enabled ||
        m_system.inputs[i].terms.empty())
      return;
  for (const input_term& t : m_input_terms) {
    const bool trapezoid = t.kind == term_kind::trapezoid;
    if ((t.kind != term_kind::triangle && !trapezoid) || !std::isfinite(t.p[0]) ||
        !std::isfinite(t.p[1]) || !std::isfinite(t.p[2]) || !std::isfinite(t.p[3]) ||
        !std::isfinite(t.height) || t.height < 0.0)
      return;
  }
  const std::uint32_t t0 = static_cast<std::uint32_t>(m_system.inputs[0].terms.size());
  const std::uint32_t t1 = static_cast<std::uint32_t>(m_system.inputs[1].terms.size());

  // The rules must be the grid `input 0 is k0 and input 1 is k1`, one rule per pair, written
  // row-major, so that the pairs of two windows, taken row by row, come in rule order.
  if (b.rule_count != t0 * t1) return;
  const std::uint32_t* s = m_dense.data() + b.first_dense;
  for (std::uint32_t ri = 0; ri < b.rule_count; ++ri)
    if (s[2 * ri] >= t0 || s[2 * ri + 1] < t0 || s[2 * ri] * t1 + (s[2 * ri + 1] - t0) != ri)
      return;
  m_bins_split = t0;
  m_bins_terms1 = t1;

  // A rule fires when w * min(mu, nu) >= tolerance, so with weights <= w_max a term can make a
  // rule fire only where its membership is >= tolerance / w_max: inside its support, at least
  // delta = tolerance / w_max * (b - a) / h from a (likewise from c, or d for a Trapezoid).
  // Outside the support the slopes are <= 0, and the tolerant comparisons cannot lift them,
  // unless a shoulder is within the tolerance of its vertex (then the band around that vertex
  // counts, conservatively). Each bin of an input gets the consecutive terms that can fire in
  // it, widened so that a value near a bin edge, whose bin index is rounded either way, is
  // covered by both bins. On a uniform partition of Triangles the bins run from peak to peak and
  // hold two terms each.
  double w_max = 0.0;
  for (std::uint32_t ri = 0; ri < b.rule_count; ++ri)
    w_max = std::max(w_max, m_dense_weight[b.first_dense / 2 + ri]);
  if (!(w_max > 0.0) || !std::isfinite(w_max)) return;
  const double reach = 0.5 * tolerance / w_max;
  std::uint32_t slot = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const std::uint32_t terms = i == 0 ? t0 : t1;
    const input_term* t = m_input_terms.data() + slot;
    input_bins bins{};
    bool uniform = terms >= 2;
    for (std::uint32_t k = 0; k < terms; ++k)
      uniform = uniform && t[k].kind == term_kind::triangle;
    const double spacing = terms >= 2 ? (t[terms - 1].p[1] - t[0].p[1]) / (terms - 1) : 0.0;
    for (std::uint32_t k = 0; k < terms && uniform; ++k)
      uniform = spacing > 0.0 && std::abs(t[k].p[1] - (t[0].p[1] + k * spacing)) < 1e-9 * spacing;
    double width;
    if (uniform) {
      bins.lo = t[0].p[1];
      bins.count = terms - 1;
      width = spacing;
    } else {
      bins.lo = m_inputs[i].minimum;
      bins.count = std::max<std::uint32_t>(16, 16 * terms);
      width = (m_inputs[i].maximum - m_inputs[i].minimum) / bins.count;
    }
    bins.hi = m_inputs[i].maximum;
    bins.inv_width = 1.0 / width;
    bins.first = static_cast<std::uint32_t>(m_bin_first.size());
    const double lo = m_inputs[i].minimum, hi = m_inputs[i].maximum;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> windows;
    std::uint32_t window = 1;
    for (std::uint32_t j = 0; j < bins.count; ++j) {
      const double edge_lo = bins.lo + j * width, edge_hi = bins.lo + (j + 1) * width;
      const double eps = 1e-9 * width + 1e-12 * (std::abs(edge_lo) + std::abs(edge_hi));
      const double from = (j == 0 ? std::min(lo, edge_lo) : edge_lo) - eps;
      const double to = (j + 1 == bins.count ? std::max(hi, edge_hi) : edge_hi) + eps;
      std::uint32_t first = terms, last = 0;
      for (std::uint32_t k = 0; k < terms; ++k) {
        const bool trapezoid = t[k].kind == term_kind::trapezoid;
        const double a = t[k].p[0], rise = t[k].p[1], h = t[k].height;
        const double fall = trapezoid ? t[k].p[2] : rise, c = trapezoid ? t[k].p[3] : t[k].p[2];
        if (!(h > 0.0)) continue;
        const double fa =
            rise - a < 2.0 * tolerance ? a - 4.0 * tolerance : a + reach * (rise - a) / h;
        const double fc =
            c - fall < 2.0 * tolerance ? c + 4.0 * tolerance : c - reach * (c - fall) / h;
        if (fa < to && fc > from) {
          first = std::min(first, k);
          last = k;
        }
      }
      if (first > last) {  // nothing fires there
        first = 0;
        last = 0;
      }
      windows.emplace_back(first, last);
      window = std::max(window, last - first + 1);
    }
    if (window > max_window) return;
    for (const auto& [first, last] : windows) {
      m_bin_first.push_back(first);
      m_bin_width.push_back(last - first + 1);
    }
    m_bins.push_back(bins);
    slot += terms;
  }
  m_sparse = true;

  // The grid path: one enabled output of sampled terms with Maximum and Centroid, rules of one
  // plain conclusion each with Minimum implication. At most max_window^2 rules fire, so at most
  // as many terms are folded, and degrees stay finite (finite weights times memberships <= h).
  if (m_outputs.size() != 1) return;
  const output_info& out = m_outputs[0];
  if (!out.enabled || !out.integral || !out.max_min_possible || out.term_count > 64 ||
      b.implication != static_cast<std::int8_t>(t_norm::minimum) ||
      max_window * max_window > max_fused)
    return;
  double h_max = 0.0;
  for (const input_term& t : m_input_terms)
    h_max = std::max(h_max, t.height);
  if (!std::isfinite(w_max * h_max)) return;
  std::vector<std::uint32_t> terms;
  for (std::uint32_t ri = 0; ri < b.rule_count; ++ri) {
    const rule_info& r = m_rules[b.first_rule + ri];
    if (r.conclusion_count != 1) return;
    const conclusion& c = m_conclusions[r.first_conclusion];
    if (c.output != 0 || c.hedge_count != 0) return;
    terms.push_back(c.term);
  }
  m_grid_term = std::move(terms);
  m_grid = true;
}

compiled_engine::state compiled_engine::make_state() const {
  state st;
  st.inputs.assign(m_inputs.size(), nan);
  st.memberships.assign(m_input_terms.size(), 0.0);
  st.outputs.assign(m_outputs.size(), nan);
  st.previous.assign(m_outputs.size(), nan);
  st.stack.assign(m_max_stack + 1, 0.0);
  st.degrees.assign(m_max_block_rules + 1, 0.0);
  st.fired.assign(m_max_block_rules + 1, 0);
  st.activated_count.assign(m_outputs.size(), 0);
  st.activated_term.assign(m_activation_slots, 0);
  st.activated_degree.assign(m_activation_slots, 0.0);
  st.activated_implication.assign(m_activation_slots, -1);
  st.merged.assign(m_output_terms.size(), 0.0);
  st.samples.assign(m_max_resolution, 0.0);
  st.samples_right.assign(m_max_resolution, 0.0);
  return st;
}

double compiled_engine::activation_degree(const state& st, std::uint32_t output,
                                          std::uint32_t term_index) const noexcept {
  const output_info& info = m_outputs[output];
  const std::uint32_t count = st.activated_count[output];
  double result = 0.0;
  for (std::uint32_t a = 0; a < count; ++a) {
    const std::uint32_t slot = info.first_activation + a;
    if (st.activated_term[slot] != term_index) continue;
    const double d = st.activated_degree[slot];
    result = info.aggregation >= 0 ? compute(static_cast<s_norm>(info.aggregation), result, d)
                                   : result + d;
  }
  return result;
}

double compiled_engine::condition(state& st, const rule_info& r,
                                  const block_info& b) const noexcept {
  const double* mu = st.memberships.data();
  if (r.simple == 1) {
    const std::uint32_t* s = m_slots.data() + r.first_slot;
    double d = mu[s[0]];
    if (r.slot_count > 1) {
      const auto conj = static_cast<t_norm>(b.conjunction);
      if (conj == t_norm::minimum) {
        for (std::uint32_t k = 1; k < r.slot_count; ++k)
          d = nan_min(d, mu[s[k]]);
      } else {
        for (std::uint32_t k = 1; k < r.slot_count; ++k)
          d = compute(conj, d, mu[s[k]]);
      }
    }
    return d;
  }
  if (r.simple == 2) {
    const std::uint32_t* s = m_slots.data() + r.first_slot;
    const auto disj = static_cast<s_norm>(b.disjunction);
    double d = mu[s[0]];
    for (std::uint32_t k = 1; k < r.slot_count; ++k)
      d = compute(disj, d, mu[s[k]]);
    return d;
  }
  double* stack = st.stack.data();
  std::size_t top = 0;
  for (std::uint32_t k = 0; k < r.op_count; ++k) {
    const op& o = m_ops[r.first_op + k];
    double degree;
    switch (o.kind) {
      case op::and_op:
        --top;
        stack[top - 1] = compute(static_cast<t_norm>(b.conjunction), stack[top - 1], stack[top]);
        continue;
      case op::or_op:
        --top;
        stack[top - 1] = compute(static_cast<s_norm>(b.disjunction), stack[top - 1], stack[top]);
        continue;
      case op::zero:
        stack[top++] = 0.0;
        continue;
      case op::any:
        degree = apply(hedge::any, nan);
        break;
      case op::output_term:
        degree = activation_degree(st, o.output, o.index);
        break;
      case op::input_term:
      default:
        degree = mu[o.index];
        break;
    }
    for (std::uint32_t h = o.hedge_count; h-- > 0;)
      degree = apply(m_hedges[o.first_hedge + h], degree);
    stack[top++] = degree;
  }
  return stack[top - 1];
}

void compiled_engine::emit(state& st, const block_info& b, std::uint32_t rule_in_block,
                           double degree) const noexcept {
  const rule_info& r = m_rules[b.first_rule + rule_in_block];
  // Hedges modify the degree cumulatively, as fuzzylite 6's Consequent::modify does: each
  // conclusion starts from the degree the previous one left (see engine::process).
  double d = degree;
  for (std::uint32_t c = 0; c < r.conclusion_count; ++c) {
    const conclusion& cc = m_conclusions[r.first_conclusion + c];
    for (std::uint32_t h = cc.hedge_count; h-- > 0;)
      d = apply(m_hedges[cc.first_hedge + h], d);
    const std::uint32_t slot =
        m_outputs[cc.output].first_activation + st.activated_count[cc.output]++;
    st.activated_term[slot] = cc.term;
    st.activated_degree[slot] = d;
    st.activated_implication[slot] = b.implication;
  }
}

void compiled_engine::process(state& st, const double* inputs, double* outputs) const noexcept {
  const std::size_t ni = m_inputs.size();
  for (std::size_t i = 0; i < ni; ++i) {
    const input_info& in = m_inputs[i];
    st.inputs[i] = in.lock_range ? clip(inputs[i], in.minimum, in.maximum) : inputs[i];
  }
  if (m_grid && grid_process(st, outputs)) return;
  std::fill(st.activated_count.begin(), st.activated_count.end(), 0u);
  if (!m_sparse || !sparse_rules(st)) general_rules(st);
  for (std::uint32_t o = 0; o < m_outputs.size(); ++o)
    outputs[o] = defuzzify(st, o);
}

bool compiled_engine::sparse_memberships(const state& st, std::uint32_t* first,
                                         std::uint32_t* window,
                                         double (*mu)[max_window]) const noexcept {
  for (std::size_t i = 0; i < 2; ++i) {
    const input_bins& bins = m_bins[i];
    const double x = st.inputs[i];
    if (!(x >= m_inputs[i].minimum && x <= bins.hi)) return false;  // NaN too
    const double v = (x - bins.lo) * bins.inv_width;
    std::uint32_t j = v > 0.0 ? static_cast<std::uint32_t>(v) : 0u;
    if (j >= bins.count) j = bins.count - 1;
    first[i] = m_bin_first[bins.first + j];
    window[i] = m_bin_width[bins.first + j];
    const input_term* t = m_input_terms.data() + (i == 0 ? 0 : m_bins_split) + first[i];
    for (std::uint32_t k = 0; k < window[i]; ++k)
      mu[i][k] = t[k].kind == term_kind::triangle ? finite_triangle(t[k].p, t[k].height, x)
                                                  : finite_trapezoid(t[k].p, t[k].height, x);
  }
  return true;
}

// Flattened: emit inlined into the rule loop (its calls cost as much as the loop).
[[gnu::flatten]] bool compiled_engine::sparse_rules(state& st) const noexcept {
  std::uint32_t window[2];
  double mu[2][max_window];
  std::uint32_t first[2];
  if (!sparse_memberships(st, first, window, mu)) return false;
  const block_info& b = m_blocks[0];
  const double* w = m_dense_weight.data() + (b.first_dense / 2);
  const std::uint32_t t1 = m_bins_terms1;
  // No membership is NaN here (finite x and vertices), where nan_min is fast_min. The pairs
  // come row by row, in rule order.
  for (std::uint32_t p = 0; p < window[0]; ++p) {
    const std::uint32_t row = (first[0] + p) * t1 + first[1];
    for (std::uint32_t q = 0; q < window[1]; ++q) {
      const std::uint32_t ri = row + q;
      const double degree = w[ri] * fast_min(mu[0][p], mu[1][q]);
      if (is_gt(degree, 0.0)) emit(st, b, ri, degree);
    }
  }
  return true;
}

[[gnu::flatten]] bool compiled_engine::grid_process(state& st, double* outputs) const noexcept {
  std::uint32_t window[2];
  double mu[2][max_window];
  std::uint32_t first[2];
  if (!sparse_memberships(st, first, window, mu)) return false;
  const block_info& b = m_blocks[0];
  const output_info& info = m_outputs[0];
  const double* w = m_dense_weight.data() + (b.first_dense / 2);
  const std::uint32_t t1 = m_bins_terms1;
  // The firing rules' degrees merged per output term, straight from the rules: no activation
  // is recorded, as nothing else reads them on this path.
  double* merged = st.merged.data() + info.first_term;
  std::uint64_t seen = 0;
  for (std::uint32_t p = 0; p < window[0]; ++p) {
    const std::uint32_t row = (first[0] + p) * t1 + first[1];
    for (std::uint32_t q = 0; q < window[1]; ++q) {
      const std::uint32_t ri = row + q;
      const double degree = w[ri] * fast_min(mu[0][p], mu[1][q]);
      if (!is_gt(degree, 0.0)) continue;
      const std::uint32_t t = m_grid_term[ri];
      const std::uint64_t bit = std::uint64_t{1} << t;
      merged[t] = (seen & bit) ? fast_max(merged[t], degree) : degree;
      seen |= bit;
    }
  }
  double result = 0.0;
  if (seen != 0) {
    // The terms in index order (the fold is a Maximum: its order does not change its value).
    std::uint32_t order[max_fused];
    double clip_at[max_fused];
    std::uint32_t distinct = 0, lo = info.stride, hi = 0;
    for (std::uint64_t left = seen; left != 0; left &= left - 1) {
      const auto t = static_cast<std::uint32_t>(std::countr_zero(left));
      order[distinct] = t;
      clip_at[distinct] = merged[t];
      ++distinct;
      widen_to_support(info.first_term + t, lo, hi);
    }
    result = clipped_centroid(info, order, clip_at, distinct, lo, hi);
  }
  outputs[0] = settle(st, 0, seen != 0, result);
  return true;
}

void compiled_engine::general_rules(state& st) const noexcept {
  const std::span<const double> values(st.inputs);
  const std::size_t nt = m_input_terms.size();
  for (std::size_t k = 0; k < nt; ++k) {
    const input_term& t = m_input_terms[k];
    const double x = st.inputs[t.variable];
    st.memberships[k] = t.kind == term_kind::triangle
                            ? triangle(t.p, t.height, x)
                            : m_input_term_full[k].membership(x, values, st.outputs);
  }
  bool any_nan = false;
  for (std::size_t k = 0; k < nt; ++k)
    any_nan = any_nan || std::isnan(st.memberships[k]);
  const double* mu = st.memberships.data();
  const std::uint32_t* slots = m_slots.data();
  std::uint32_t* fired = st.fired.data();
  double* degrees = st.degrees.data();
  for (const block_info& b : m_blocks) {
    const bool minimum = b.conjunction == static_cast<std::int8_t>(t_norm::minimum);
    // Degrees of all rules first, collecting the firing ones without a branch per rule.
    std::uint32_t fired_count = 0;
    if (b.dense_arity == 2 && b.first_offset >= 0 && !any_nan) {
      // A rule whose first proposition is <= 0 cannot fire (weights are >= 0 and nothing is
      // NaN), so only the rules under the holding first propositions are evaluated.
      const std::uint32_t* s = m_dense.data() + b.first_dense;
      const double* w = m_dense_weight.data() + (b.first_dense / 2);
      const std::uint32_t* offset = m_by_first_offset.data() + b.first_offset;
      for (std::uint32_t slot = 0; slot < nt; ++slot) {
        if (!(mu[slot] > 0.0)) continue;
        for (std::uint32_t q = offset[slot]; q < offset[slot + 1]; ++q) {
          const std::uint32_t ri = m_by_first[q];
          const double degree = w[ri] * nan_min(mu[s[2 * ri]], mu[s[2 * ri + 1]]);
          degrees[ri] = degree;
          fired[fired_count] = ri;
          fired_count += is_gt(degree, 0.0) ? 1u : 0u;
        }
      }
      // Emit in rule order, as the rules are written.
      for (std::uint32_t f = 1; f < fired_count; ++f) {
        const std::uint32_t v = fired[f];
        std::uint32_t g = f;
        for (; g > 0 && fired[g - 1] > v; --g)
          fired[g] = fired[g - 1];
        fired[g] = v;
      }
      for (std::uint32_t f = 0; f < fired_count; ++f)
        emit(st, b, fired[f], degrees[fired[f]]);
      continue;
    }
    if (b.dense_arity == 2) {
      const std::uint32_t* s = m_dense.data() + b.first_dense;
      const double* w = m_dense_weight.data() + (b.first_dense / 2);
      for (std::uint32_t ri = 0; ri < b.rule_count; ++ri) {
        const double degree = w[ri] * nan_min(mu[s[2 * ri]], mu[s[2 * ri + 1]]);
        degrees[ri] = degree;
        fired[fired_count] = ri;
        fired_count += is_gt(degree, 0.0) ? 1u : 0u;
      }
      for (std::uint32_t f = 0; f < fired_count; ++f)
        emit(st, b, fired[f], degrees[fired[f]]);
      continue;
    }
    for (std::uint32_t ri = 0; ri < b.rule_count; ++ri) {
      const rule_info& r = m_rules[b.first_rule + ri];
      double c;
      if (r.simple == 1 && minimum) {
        const std::uint32_t* s = slots + r.first_slot;
        c = mu[s[0]];
        for (std::uint32_t k = 1; k < r.slot_count; ++k)
          c = nan_min(c, mu[s[k]]);
      } else {
        c = condition(st, r, b);
      }
      const double degree = r.weight * c;
      degrees[ri] = degree;
      fired[fired_count] = ri;
      fired_count += is_gt(degree, 0.0) ? 1u : 0u;
      if (b.reads_outputs && fired_count > 0) {
        emit(st, b, fired[0], degree);
        fired_count = 0;
      }
    }
    for (std::uint32_t f = 0; f < fired_count; ++f)
      emit(st, b, fired[f], degrees[fired[f]]);
  }
}

double compiled_engine::defuzzify(state& st, std::uint32_t o) const noexcept {
  const output_info& info = m_outputs[o];
  if (!info.enabled) return st.outputs[o];
  const bool activated = st.activated_count[o] != 0;
  double result = 0.0;
  if (activated) result = info.integral ? integral(st, info, o) : weighted(st, info, o);
  return settle(st, o, activated, result);
}

double compiled_engine::settle(state& st, std::uint32_t o, bool activated,
                               double result) const noexcept {
  const output_info& info = m_outputs[o];
  double& value = st.outputs[o];
  if (std::isfinite(value)) st.previous[o] = value;
  if (!activated)
    result =
        (info.lock_previous && !std::isnan(st.previous[o])) ? st.previous[o] : info.default_value;
  value = info.lock_range ? clip(result, info.minimum, info.maximum) : result;
  return value;
}

double compiled_engine::clipped_centroid(const output_info& info, const std::uint32_t* order,
                                         const double* clip_at, std::uint32_t distinct,
                                         std::uint32_t lo, std::uint32_t hi) const noexcept {
  if (lo >= hi) return nan;  // every sample is 0: 0 / 0
  const double* xs = m_table.data() + info.first_x;
  const double* rows[max_fused];
  for (std::uint32_t k = 0; k < distinct; ++k)
    rows[k] = m_table.data() + info.first_row + static_cast<std::size_t>(order[k]) * info.stride;
  switch (distinct) {
    case 1:
      return fused_centroid<1>(rows, clip_at, xs, lo, hi);
    case 2:
      return fused_centroid<2>(rows, clip_at, xs, lo, hi);
    case 3:
      return fused_centroid<3>(rows, clip_at, xs, lo, hi);
    case 4:
      return fused_centroid<4>(rows, clip_at, xs, lo, hi);
    default:
      return fused_centroid<max_fused>(rows, clip_at, xs, lo, hi, distinct);
  }
}

double compiled_engine::weighted(const state& st, const output_info& info,
                                 std::uint32_t o) const noexcept {
  const std::span<const double> values(st.inputs);
  const bool takagi_sugeno = info.defuzz.type == weighted_type::takagi_sugeno;
  double sum = 0.0;
  double weights = 0.0;
  for (std::uint32_t a = 0; a < st.activated_count[o]; ++a) {
    const std::uint32_t slot = info.first_activation + a;
    const double w = st.activated_degree[slot];
    const term& t = m_output_terms[info.first_term + st.activated_term[slot]];
    const double z = !takagi_sugeno ? t.tsukamoto(w, info.minimum, info.maximum, values, st.outputs)
                     : t.kind() == term_kind::constant ? t.parameters()[0]
                                                       : t.membership(w, values, st.outputs);
    sum += w * z;
    weights += w;
  }
  return info.defuzz.kind == defuzzifier_kind::weighted_average ? sum / weights : sum;
}

double compiled_engine::integral(state& st, const output_info& info,
                                 std::uint32_t o) const noexcept {
  if (!std::isfinite(info.minimum + info.maximum)) return nan;
  const std::uint32_t n = static_cast<std::uint32_t>(info.defuzz.resolution);
  const std::uint32_t count = st.activated_count[o];
  const double* xs = m_table.data() + info.first_x;
  double* mu = st.samples.data();

  bool max_min = info.max_min_possible;
  for (std::uint32_t a = 0; a < count && max_min; ++a) {
    const std::uint32_t slot = info.first_activation + a;
    max_min = st.activated_implication[slot] == static_cast<std::int8_t>(t_norm::minimum) &&
              std::isfinite(st.activated_degree[slot]);
  }
  if (max_min) {
    // max_r min(T_r(x), d_r) == max_t min(T_t(x), max of d over t's activations), exactly; and
    // samples outside every activated term's support stay 0 and add nothing to the sums.
    double* merged = st.merged.data() + info.first_term;
    std::uint32_t lo = n, hi = 0;
    // One pass over [lo, hi) folding every distinct activated term into each sample, summed as
    // fused_centroid does. Outside its support a row is <= 0, which leaves the fold (it starts at
    // 0) as it was, so the terms need no bounds of their own.
    std::uint32_t order[max_fused];
    std::uint32_t distinct = 0;
    std::uint64_t seen = 0;
    const bool fuse = info.term_count <= 64;
    for (std::uint32_t a = 0; a < count && fuse; ++a) {
      const std::uint32_t slot = info.first_activation + a;
      const std::uint32_t t = st.activated_term[slot];
      const std::uint64_t bit = std::uint64_t{1} << t;
      if (!(seen & bit)) {
        seen |= bit;
        merged[t] = 0.0;
        if (distinct < max_fused) order[distinct] = t;
        ++distinct;
        widen_to_support(info.first_term + t, lo, hi);
      }
      merged[t] = fast_max(merged[t], st.activated_degree[slot]);
    }
    if (fuse && distinct <= max_fused) {
      double clip_at[max_fused];
      for (std::uint32_t k = 0; k < distinct; ++k)
        clip_at[k] = merged[order[k]];
      return clipped_centroid(info, order, clip_at, distinct, lo, hi);
    }
    lo = n;
    hi = 0;
    for (std::uint32_t a = 0; a < count; ++a)
      merged[st.activated_term[info.first_activation + a]] = 0.0;
    for (std::uint32_t a = 0; a < count; ++a) {
      const std::uint32_t slot = info.first_activation + a;
      const std::uint32_t t = st.activated_term[slot];
      merged[t] = fast_max(merged[t], st.activated_degree[slot]);
      widen_to_support(info.first_term + t, lo, hi);
    }
    if (lo >= hi) return nan;  // every sample is 0: 0 / 0
    for (std::uint32_t i = lo; i < hi; ++i)
      mu[i] = 0.0;
    for (std::uint32_t a = 0; a < count; ++a) {
      const std::uint32_t t = st.activated_term[info.first_activation + a];
      const double d = merged[t];
      if (d < 0.0) continue;  // this term is done
      merged[t] = -1.0;
      const double* row =
          m_table.data() + info.first_row + static_cast<std::size_t>(t) * info.stride;
      const std::uint32_t b = m_support_begin[info.first_term + t];
      const std::uint32_t e = m_support_end[info.first_term + t];
      for (std::uint32_t i = b; i < e; ++i)
        mu[i] = fast_max(mu[i], fast_min(row[i], d));
    }
    double area = 0.0;
    double xcentroid = 0.0;
    for (std::uint32_t i = lo; i < hi; ++i) {
      xcentroid += mu[i] * xs[i];
      area += mu[i];
    }
    return xcentroid / area;
  }

  const auto agg = static_cast<s_norm>(info.aggregation);
  const bool bisector = info.defuzz.kind == defuzzifier_kind::bisector;
  double* mu_right = st.samples_right.data();
  const std::span<const double> values(st.inputs);
  auto fold = [&](double* out, const double* at, std::uint32_t first_row) {
    for (std::uint32_t i = 0; i < n; ++i)
      out[i] = 0.0;
    for (std::uint32_t a = 0; a < count; ++a) {
      const std::uint32_t slot = info.first_activation + a;
      const std::uint32_t t = st.activated_term[slot];
      const double d = st.activated_degree[slot];
      const auto imp = static_cast<t_norm>(st.activated_implication[slot]);
      const term& term_t = m_output_terms[info.first_term + t];
      if (term_t.kind() == term_kind::function) {
        // Not sampled when compiling: its value follows the variables, and x.
        for (std::uint32_t i = 0; i < n; ++i)
          out[i] =
              compute(agg, out[i], compute(imp, term_t.membership(at[i], values, st.outputs), d));
      } else if (term_t.depends_on_inputs()) {
        const double y = term_t.membership(0.0, values);
        for (std::uint32_t i = 0; i < n; ++i)
          out[i] = compute(agg, out[i], compute(imp, y, d));
      } else {
        const double* row = m_table.data() + first_row + static_cast<std::size_t>(t) * info.stride;
        for (std::uint32_t i = 0; i < n; ++i)
          out[i] = compute(agg, out[i], compute(imp, row[i], d));
      }
    }
  };
  fold(mu, xs, info.first_row);
  if (bisector) fold(mu_right, m_table.data() + info.first_right, info.first_right + info.stride);

  switch (info.defuzz.kind) {
    case defuzzifier_kind::centroid: {
      double area = 0.0, xcentroid = 0.0;
      for (std::uint32_t i = 0; i < n; ++i) {
        xcentroid += mu[i] * xs[i];
        area += mu[i];
      }
      return xcentroid / area;
    }
    case defuzzifier_kind::bisector: {
      const double* xr = m_table.data() + info.first_right;
      std::uint32_t left = 0, right = 0;
      double left_area = 0.0, right_area = 0.0;
      double x_left = info.minimum, x_right = info.maximum;
      for (std::uint32_t counter = 0; counter < n; ++counter) {
        if (is_le(left_area, right_area)) {
          x_left = xs[left];
          left_area += mu[left];
          ++left;
        } else {
          x_right = xr[right];
          right_area += mu_right[right];
          ++right;
        }
      }
      return (left_area * x_right + right_area * x_left) / (left_area + right_area);
    }
    case defuzzifier_kind::mean_of_maximum: {
      double ymax = -1.0, xsmallest = info.minimum, xlargest = info.maximum;
      bool same_plateau = false;
      for (std::uint32_t i = 0; i < n; ++i) {
        const double y = mu[i];
        if (is_gt(y, ymax)) {
          ymax = y;
          xsmallest = xs[i];
          xlargest = xs[i];
          same_plateau = true;
        } else if (same_plateau && is_eq(y, ymax)) {
          xlargest = xs[i];
        } else if (is_lt(y, ymax)) {
          same_plateau = false;
        }
      }
      return 0.5 * (xlargest + xsmallest);
    }
    case defuzzifier_kind::smallest_of_maximum: {
      double ymax = -1.0, xsmallest = info.minimum;
      for (std::uint32_t i = 0; i < n; ++i)
        if (is_gt(mu[i], ymax)) {
          xsmallest = xs[i];
          ymax = mu[i];
        }
      return xsmallest;
    }
    case defuzzifier_kind::largest_of_maximum: {
      double ymax = -1.0, xlargest = info.maximum;
      for (std::uint32_t i = 0; i < n; ++i)
        if (is_ge(mu[i], ymax)) {
          ymax = mu[i];
          xlargest = xs[i];
        }
      return xlargest;
    }
    default:
      return nan;
  }
}

}  // namespace gnp::fuzzy

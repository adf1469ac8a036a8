#include "compare/significance.hpp"

#include <cmath>

#include "compare/report.hpp"

namespace gnp::compare {

std::vector<comparison> comparison_family(const compare_config& c) {
  std::vector<comparison> out;
  if (!c.reference.empty()) {
    const std::size_t ref = c.method_index(c.reference);
    for (std::size_t i = 0; i < c.methods.size(); ++i)
      if (i != ref) out.push_back({i, ref, true});
  }
  for (const auto& [first, second] : c.pairs) {
    const std::size_t a = c.method_index(first), b = c.method_index(second);
    bool seen = false;
    for (const auto& x : out)
      seen = seen || (x.a == a && x.b == b) || (x.a == b && x.b == a);
    if (!seen) out.push_back({a, b, false});
  }
  return out;
}

namespace {

std::vector<double> defined_values(const std::vector<seed_result>& seeds, std::size_t scope,
                                   std::size_t metric) {
  std::vector<double> v;
  for (const auto& r : seeds) {
    const double x = r.scopes.at(scope).second.at(metric);
    if (!std::isnan(x)) v.push_back(x);
  }
  return v;
}

double mean_or_nan(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0.0;
  for (const double x : v)
    s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace

significance compute_significance(const compare_config& c,
                                  const std::vector<std::vector<seed_result>>& results) {
  significance out;
  out.family = comparison_family(c);
  for (std::size_t k = 0; k < compare_metrics().size(); ++k)
    if (compare_metrics()[k].tested) out.metrics.push_back(k);
  const std::size_t scopes =
      results.empty() || results.front().empty() ? 0 : results.front().front().scopes.size();
  out.cells.resize(scopes);
  for (std::size_t s = 0; s < scopes; ++s)
    for (const std::size_t metric : out.metrics) {
      std::vector<comparison_cell> cells;
      std::vector<double> welch_p, u_p;
      for (const comparison& cmp : out.family) {
        const auto a = defined_values(results[cmp.a], s, metric);
        const auto b = defined_values(results[cmp.b], s, metric);
        comparison_cell cell;
        cell.n_a = a.size();
        cell.n_b = b.size();
        cell.mean_a = mean_or_nan(a);
        cell.mean_b = mean_or_nan(b);
        cell.welch = welch_t_test(a, b);
        cell.u = mann_whitney_u(a, b);
        cell.cliffs_delta = cliffs_delta(a, b);
        welch_p.push_back(cell.welch.p);
        u_p.push_back(cell.u.p);
        cells.push_back(cell);
      }
      const auto welch_holm = holm_adjust(welch_p), u_holm = holm_adjust(u_p);
      for (std::size_t i = 0; i < cells.size(); ++i) {
        cells[i].welch_holm = welch_holm[i];
        cells[i].u_holm = u_holm[i];
      }
      out.cells[s].push_back(std::move(cells));
    }
  return out;
}

}  // namespace gnp::compare

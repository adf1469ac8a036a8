#include "compare/hypothesis_tests.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <boost/math/distributions/students_t.hpp>

namespace gnp::compare {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v)
    s += x;
  return s / static_cast<double>(v.size());
}

double variance_of(const std::vector<double>& v, double mean) {
  double s = 0.0;
  for (const double x : v)
    s += (x - mean) * (x - mean);
  return s / static_cast<double>(v.size() - 1);
}

// P(T_df <= t).
double student_t_cdf(double df, double t) {
  if (std::isnan(t) || std::isnan(df)) return nan;
  if (std::isinf(t)) return t < 0 ? 0.0 : 1.0;
  return boost::math::cdf(boost::math::students_t_distribution<double>(df), t);
}

// P(Z >= z) for a standard normal Z.
double normal_sf(double z) {
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace

welch_result welch_t_test(const std::vector<double>& x, const std::vector<double>& y) {
  welch_result r{nan, nan, nan};
  if (x.size() < 2 || y.size() < 2) return r;
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double mx = mean_of(x), my = mean_of(y);
  const double vnx = variance_of(x, mx) / nx, vny = variance_of(y, my) / ny;
  r.df = (vnx + vny) * (vnx + vny) / (vnx * vnx / (nx - 1) + vny * vny / (ny - 1));
  if (std::isnan(r.df)) r.df = 1.0;  // both variances zero: the value does not matter
  r.t = (mx - my) / std::sqrt(vnx + vny);
  r.p = 2.0 * student_t_cdf(r.df, -std::abs(r.t));
  return r;
}

double mann_whitney_exact_sf(std::size_t n1, std::size_t n2, double u) {
  const std::size_t m = std::min(n1, n2), n = std::max(n1, n2);
  // The counts of U = k are the coefficients of the Gaussian binomial [m + n choose m]_q,
  // built as the product over j = 1..m of (1 - q^(n + j)) / (1 - q^j); after step j they are
  // those of [n + j choose j]_q, of degree j n.
  std::vector<double> counts{1.0};
  for (std::size_t j = 1; j <= m; ++j) {
    std::vector<double> times(counts.size() + n + j, 0.0);
    for (std::size_t k = 0; k < counts.size(); ++k) {
      times[k] += counts[k];
      times[k + n + j] -= counts[k];
    }
    std::vector<double> next(j * n + 1, 0.0);
    for (std::size_t k = 0; k < next.size(); ++k)
      next[k] = times[k] + (k >= j ? next[k - j] : 0.0);
    counts = std::move(next);
  }
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  // SciPy sums the lower tail up to m n - u, which by symmetry is P(U >= u).
  const double top = static_cast<double>(m * n) - u;
  double tail = 0.0;
  for (std::size_t k = 0; k < counts.size() && static_cast<double>(k) <= top; ++k)
    tail += counts[k] / total;
  return tail;
}

mann_whitney_result mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y) {
  mann_whitney_result r{nan, nan, u_method::asymptotic};
  if (x.empty() || y.empty()) return r;
  const std::size_t n1 = x.size(), n2 = y.size(), n = n1 + n2;
  std::vector<double> pooled(x);
  pooled.insert(pooled.end(), y.begin(), y.end());
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pooled[a] < pooled[b]; });
  // Average ranks (1-based) of tied runs, and the tie term sum(t^3 - t).
  std::vector<double> rank(n);
  double tie_term = 0.0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && pooled[order[j + 1]] == pooled[order[i]])
      ++j;
    const double average = (static_cast<double>(i + 1) + static_cast<double>(j + 1)) / 2.0;
    for (std::size_t k = i; k <= j; ++k)
      rank[order[k]] = average;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  double r1 = 0.0;
  for (std::size_t i = 0; i < n1; ++i)
    r1 += rank[i];
  const double dn1 = static_cast<double>(n1), dn2 = static_cast<double>(n2);
  r.u1 = r1 - dn1 * (dn1 + 1.0) / 2.0;
  const double u = std::max(r.u1, dn1 * dn2 - r.u1);
  const bool ties = tie_term > 0.0;
  r.method = (n1 > 8 && n2 > 8) || ties ? u_method::asymptotic : u_method::exact;
  double p = 0.0;
  if (r.method == u_method::exact) {
    p = 2.0 * mann_whitney_exact_sf(n1, n2, u);
  } else {
    const double dn = static_cast<double>(n);
    const double s = std::sqrt(dn1 * dn2 / 12.0 * ((dn + 1.0) - tie_term / (dn * (dn - 1.0))));
    // s = 0 (every value equal) gives z = -inf and p = 1, as in SciPy.
    p = 2.0 * normal_sf((u - dn1 * dn2 / 2.0 - 0.5) / s);
  }
  r.p = std::clamp(p, 0.0, 1.0);
  return r;
}

double cliffs_delta(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) return nan;
  long long more = 0, less = 0;
  for (const double a : x)
    for (const double b : y) {
      more += a > b;
      less += a < b;
    }
  return static_cast<double>(more - less) /
         (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isnan(p[i])) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(p.size(), nan);
  const double m = static_cast<double>(order.size());
  double running = 0.0;
  for (std::size_t j = 0; j < order.size(); ++j) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(j)) * p[order[j]]));
    out[order[j]] = running;
  }
  return out;
}

}  // namespace gnp::compare

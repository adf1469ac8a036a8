#pragma once
// Two-sample hypothesis tests and an effect size for the seeds of two methods, computed as
// SciPy 1.10 computes them (the test suite checks them against SciPy to 1e-9):
//
// - Welch's t-test, `scipy.stats.ttest_ind(x, y, equal_var=False)`: t = (mean x - mean y) /
//   sqrt(vx/nx + vy/ny) with sample variances (n - 1), Welch-Satterthwaite degrees of freedom
//   (1 where they are 0/0, i.e. both variances zero), two-sided p = 2 P(T_df <= -|t|), the
//   Student t distribution from Boost.Math.
// - The Mann-Whitney U test, `scipy.stats.mannwhitneyu(x, y)` (two-sided, continuity
//   correction, method "auto"): U1 = R1 - nx (nx + 1) / 2 from the average ranks of the pooled
//   sample, U = max(U1, nx ny - U1). "auto" is SciPy's rule in its code: exact when either
//   sample has at most 8 values and the pooled sample has no ties, p = 2 P(U' >= U) under the
//   exact null distribution (no tie correction); otherwise the normal approximation
//   z = (U - nx ny / 2 - 1/2) / s with the tie-corrected
//   s = sqrt(nx ny / 12 ((n + 1) - sum(t^3 - t) / (n (n - 1)))), p = 2 P(Z >= z). p is clipped
//   to [0, 1].
// - Holm's step-down correction of a family of p-values.
// - Cliff's delta, (#(x_i > y_j) - #(x_i < y_j)) / (nx ny), in [-1, 1]: positive when x tends
//   to be larger.
//
// Undefined results are NaN: fewer than two values for the t-test, an empty sample, t = 0/0
// (two equal constant samples). Callers leave NaN values out of the samples first.

#include <cstddef>
#include <vector>

namespace gnp::compare {

struct welch_result {
  double t = 0.0;
  double df = 0.0;
  double p = 0.0;  ///< two-sided
};

welch_result welch_t_test(const std::vector<double>& x, const std::vector<double>& y);

enum class u_method { exact, asymptotic };

struct mann_whitney_result {
  double u1 = 0.0;  ///< U of x (SciPy's `statistic`)
  double p = 0.0;   ///< two-sided
  u_method method = u_method::asymptotic;
};

mann_whitney_result mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y);

/// P(U >= u) for the U statistic of samples of sizes n1 and n2 without ties; exact while the
/// number of arrangements C(n1 + n2, n1) stays below 2^53 (counts are kept in doubles).
double mann_whitney_exact_sf(std::size_t n1, std::size_t n2, double u);

double cliffs_delta(const std::vector<double>& x, const std::vector<double>& y);

/// Holm's adjusted p-values, in the order given: with the m finite p-values sorted ascending,
/// p'_(i) = min(1, max over j <= i of (m - j + 1) p_(j)). NaN entries stay NaN and do not count
/// in m.
std::vector<double> holm_adjust(const std::vector<double>& p);

}  // namespace gnp::compare

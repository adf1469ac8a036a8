#pragma once
// Which rows of a suite differ: every method against the reference method, and the listed
// pairs, tested per scope and metric over the seeds (hypothesis_tests.hpp).
//
// The family of comparisons is the same for every scope and metric: the reference against every
// other method in config order, then each pair of `pairs` that is not already among them
// (either order). Holm's correction runs over that family, separately for every scope, metric
// and test (Welch, Mann-Whitney): a family of m comparisons multiplies the smallest p-value by m.
// Each comparison takes the seeds' values of both methods, undefined ones (NaN) left out; the
// samples are treated as independent (the tests do not pair seed s of one method with seed s of
// the other). Cost columns (evaluations, simulated steps) are not tested.

#include <cstddef>
#include <string>
#include <vector>

#include "compare/compare_config.hpp"
#include "compare/hypothesis_tests.hpp"

namespace gnp::compare {

struct seed_result;

struct comparison {
  std::size_t a = 0;  ///< method index
  std::size_t b = 0;  ///< method index (the reference for comparisons against it)
  bool against_reference = false;
};

/// The family (see above); empty without a reference and pairs.
std::vector<comparison> comparison_family(const compare_config& config);

struct comparison_cell {
  std::size_t n_a = 0, n_b = 0;  ///< defined values
  double mean_a = 0.0, mean_b = 0.0;
  welch_result welch;
  double welch_holm = 0.0;
  mann_whitney_result u;
  double u_holm = 0.0;
  double cliffs_delta = 0.0;  ///< a against b
};

struct significance {
  std::vector<comparison> family;
  std::vector<std::size_t> metrics;  ///< indices into compare_metrics() of the tested metrics
  /// cells[scope][k][c]: scope (as in the results), tested metric k, comparison c.
  std::vector<std::vector<std::vector<comparison_cell>>> cells;
};

/// results[i]: the seeds of method i (config order), each with every scope.
significance compute_significance(const compare_config& config,
                                  const std::vector<std::vector<seed_result>>& results);

}  // namespace gnp::compare

#pragma once
// The report of a suite, in OUT/:
//   summary.csv      one row per method and scope ("all" pooled, then each scenario): for every
//                    metric its mean and 95% CI half-width over the seeds, and for every tested
//                    metric the comparison with the reference method: Welch and Mann-Whitney
//                    p-values, raw and Holm-corrected, and Cliff's delta (empty for the
//                    reference itself)
//   comparisons.csv  every comparison of the family (significance.hpp), per scope and metric
//   summary.json     all of it with n, sd, low, high and the per-seed values
//   timing.csv       seconds per method: the only non-deterministic numbers
//   README.md        the tables, the significance tables, the feature table, the figure list
// Everything but timing.csv and the README's seconds is a deterministic function of the config
// and the seeds: the same bytes at any thread count.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/compare_config.hpp"
#include "compare/plan.hpp"
#include "compare/significance.hpp"
#include "core/statistics.hpp"

namespace gnp::soccer {
class test_battery;
}

namespace gnp::compare {

struct compare_options;

/// The version of test.json and summary.json.
inline constexpr int report_format_version = 2;

/// One column of the summary: a per method-seed value and how it is named and documented.
struct compare_metric {
  const char* name;  ///< column stem, e.g. "balls_per_minute"
  const char* label;
  const char* unit;
  bool tested;  ///< compared between methods (not the cost columns)
};
/// The measured columns, in table order (cost columns last).
const std::vector<compare_metric>& compare_metrics();

/// Everything measured for one method and seed, as read back from its test.json.
struct seed_result {
  std::uint64_t seed = 0;
  /// Per scope ("all", then the scenario ids): metric name -> value (NaN where undefined).
  std::vector<std::pair<std::string, std::vector<double>>> scopes;
  double seconds = 0.0;
};

/// Metric values of one scope of a test.json document (the order of compare_metrics()).
std::vector<double> scope_values(const nlohmann::json& scope, const nlohmann::json& cost);

/// "all", then the test scenario ids.
std::vector<std::string> scope_names(const compare_config& config);

/// Mean and 95% confidence interval over the seeds of one method, scope and metric.
confidence_interval seed_interval(const std::vector<seed_result>& seeds, std::size_t scope,
                                  std::size_t metric);

/// A finished method-seed's results.
seed_result read_result(const compare_config& config, const method_seed& ms);

using suite_results = std::vector<std::vector<seed_result>>;  ///< [method][seed]

std::string summary_csv(const compare_config& config, const suite_results& results,
                        const significance& sig);
std::string comparisons_csv(const compare_config& config, const significance& sig);
nlohmann::json summary_json(const compare_config& config, const suite_results& results,
                            const significance& sig);
std::string timing_csv(const compare_config& config, const suite_results& results);
std::string readme(const compare_config& config, const compare_options& options,
                   const soccer::test_battery& battery, const suite_results& results,
                   const significance& sig);

/// Reads every method-seed's results and writes the report files.
void write_report(const compare_config& config, const compare_options& options,
                  const soccer::test_battery& battery,
                  const std::vector<std::vector<method_seed>>& plan);

}  // namespace gnp::compare

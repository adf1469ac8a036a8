#pragma once
// Benchmark suites run by `gnp bench --suite ID`. A suite measures (it never asserts), prints a
// human-readable table and returns its figures as JSON, which `--json FILE` writes together with
// `machine_info()` so results are kept as data with the machine they came from.

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gnp {

struct bench_options {
  std::vector<int> threads;  ///< thread counts to measure; default 1..hardware concurrency
  double min_seconds = 1.0;  ///< minimum measuring time per configuration
  int repetitions = 5;       ///< repeats; suites report the median (and the minimum)
  bool quick = false;        ///< a short smoke profile, for tests of the bench command itself
};

struct bench_suite {
  std::string id;
  std::string doc;
  std::function<nlohmann::json(const bench_options&, std::ostream& table)> run;
};

void add_bench_suite(bench_suite suite);
const std::vector<bench_suite>& bench_suites();

/// CPU model, core count, compiler, build type and library versions.
nlohmann::json machine_info();

/// Runs an experiment config (resolved or not) with the engine in a fresh temporary run
/// directory, removed afterwards, and returns its timing.csv: one map of column name to value
/// per generation, in order. `label` keeps concurrent runs' directories apart.
std::vector<std::map<std::string, double>> run_timed_experiment(const nlohmann::json& config,
                                                                int threads,
                                                                const std::string& label);

/// Median of a non-empty sample (the sample is copied).
double median(std::vector<double> sample);

}  // namespace gnp

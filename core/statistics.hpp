#pragma once
// Per-generation statistics. `stats.csv` holds exactly these columns and nothing that depends on
// timing, so two runs with the same config and seed give byte-identical files.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/population.hpp"

namespace gnp {

struct generation_stats {
  std::uint64_t generation = 0;
  std::uint64_t evaluations = 0;  ///< cumulative, hill-climbing included
  double best = 0, mean = 0, median = 0, worst = 0, stddev = 0;
  std::uint64_t unique_genomes = 0;
  double best_so_far = 0;
  double top3_mean = 0;  ///< mean fitness of the three fittest (all of them when fewer)
};

/// Buffers `summarize` works in; a caller that keeps one allocates nothing per generation.
struct summary_scratch {
  std::vector<double> values;
  std::vector<std::uint64_t> hashes;
};

/// Summary of the evaluated population (NaN fitness values are left out of the moments).
template <Genome G>
generation_stats summarize(const population<G>& pop, std::uint64_t generation,
                           std::uint64_t evaluations, double best_so_far, summary_scratch& scratch);
template <Genome G>
generation_stats summarize(const population<G>& pop, std::uint64_t generation,
                           std::uint64_t evaluations, double best_so_far) {
  summary_scratch scratch;
  return summarize(pop, generation, evaluations, best_so_far, scratch);
}

std::string stats_csv_header();
std::string stats_csv_row(const generation_stats& s);
/// Appends `stats_csv_row(s)` to `out` (no temporary strings).
void append_stats_csv_row(std::string& out, const generation_stats& s);

void to_json(nlohmann::json& j, const generation_stats& s);
void from_json(const nlohmann::json& j, generation_stats& s);

/// Moments of a sample in a fixed summation order (deterministic).
generation_stats summarize_values(std::vector<double> values);
/// The same, reordering (and dropping the NaN values of) `values` in place.
generation_stats summarize_values_in_place(std::vector<double>& values);

/// The mean of a sample with its two-sided confidence interval from Student's t distribution:
/// mean +- t(1 - (1 - level) / 2, n - 1) * sd / sqrt(n), sd the sample standard deviation.
struct confidence_interval {
  std::size_t n = 0;         ///< values used (NaN values are left out)
  double mean = 0;           ///< NaN without values
  double sd = 0;             ///< NaN with fewer than two values
  double half_width = 0;     ///< NaN with fewer than two values
  double low = 0, high = 0;  ///< mean -+ half_width
};

/// Values summed in the order given, so the same sample always gives the same bits. `level` in
/// (0, 1); 0.95 by default. Throws std::invalid_argument for a level outside (0, 1).
confidence_interval mean_confidence_interval(const std::vector<double>& values,
                                             double level = 0.95);

/// P(T <= t) for Student's t with `dof` > 0 degrees of freedom.
double student_t_cdf(double t, double dof);
/// The t with P(T <= t) = p, p in (0, 1) (e.g. 12.706 for p = 0.975, dof = 1). Throws
/// std::invalid_argument for p outside (0, 1) or dof <= 0.
double student_t_quantile(double p, double dof);

template <Genome G>
generation_stats summarize(const population<G>& pop, std::uint64_t generation,
                           std::uint64_t evaluations, double best_so_far,
                           summary_scratch& scratch) {
  std::vector<double>& values = scratch.values;
  std::vector<std::uint64_t>& hashes = scratch.hashes;
  values.clear();
  hashes.clear();
  for (const auto& ind : pop) {
    values.push_back(ind.fitness);
    hashes.push_back(genome_hash(ind.genome));
  }
  generation_stats s = summarize_values_in_place(values);
  std::sort(hashes.begin(), hashes.end());
  s.unique_genomes =
      static_cast<std::uint64_t>(std::unique(hashes.begin(), hashes.end()) - hashes.begin());
  s.generation = generation;
  s.evaluations = evaluations;
  s.best_so_far = best_so_far;
  return s;
}

}  // namespace gnp

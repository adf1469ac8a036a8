#include "core/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/json_io.hpp"

namespace gnp {

generation_stats summarize_values(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
               values.end());
  generation_stats s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty()) {
    s.best = s.mean = s.median = s.worst = s.stddev = nan;
    return s;
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.worst = values.front();
  s.best = values.back();
  s.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  // Sorted-order summation: the same numbers always give the same bits.
  double sum = 0;
  for (const double v : values)
    sum += v;
  s.mean = sum / static_cast<double>(n);
  double sq = 0;
  for (const double v : values)
    sq += (v - s.mean) * (v - s.mean);
  s.stddev = n > 1 ? std::sqrt(sq / static_cast<double>(n - 1)) : 0.0;
  return s;
}

std::string stats_csv_header() {
  return "generation,evaluations,best,mean,median,worst,stddev,unique_genomes,best_so_far\n";
}

std::string stats_csv_row(const generation_stats& s) {
  return std::to_string(s.generation) + "," + std::to_string(s.evaluations) + "," +
         format_double(s.best) + "," + format_double(s.mean) + "," + format_double(s.median) + "," +
         format_double(s.worst) + "," + format_double(s.stddev) + "," +
         std::to_string(s.unique_genomes) + "," + format_double(s.best_so_far) + "\n";
}

namespace {
nlohmann::json num(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
}
double from(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}
}  // namespace

void to_json(nlohmann::json& j, const generation_stats& s) {
  j = {{"generation", s.generation},
       {"evaluations", s.evaluations},
       {"best", num(s.best)},
       {"mean", num(s.mean)},
       {"median", num(s.median)},
       {"worst", num(s.worst)},
       {"stddev", num(s.stddev)},
       {"unique_genomes", s.unique_genomes},
       {"best_so_far", num(s.best_so_far)}};
}

void from_json(const nlohmann::json& j, generation_stats& s) {
  s.generation = j.at("generation").get<std::uint64_t>();
  s.evaluations = j.at("evaluations").get<std::uint64_t>();
  s.best = from(j.at("best"));
  s.mean = from(j.at("mean"));
  s.median = from(j.at("median"));
  s.worst = from(j.at("worst"));
  s.stddev = from(j.at("stddev"));
  s.unique_genomes = j.at("unique_genomes").get<std::uint64_t>();
  s.best_so_far = from(j.at("best_so_far"));
}

}  // namespace gnp

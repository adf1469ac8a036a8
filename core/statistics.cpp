#include "core/statistics.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/json_io.hpp"

namespace gnp {

generation_stats summarize_values(std::vector<double> values) {
  return summarize_values_in_place(values);
}

generation_stats summarize_values_in_place(std::vector<double>& values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
               values.end());
  generation_stats s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty()) {
    s.best = s.mean = s.median = s.worst = s.stddev = s.top3_mean = nan;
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
  const std::size_t top = std::min<std::size_t>(3, n);
  double top_sum = 0;
  for (std::size_t i = n - top; i < n; ++i)
    top_sum += values[i];
  s.top3_mean = top_sum / static_cast<double>(top);
  double sq = 0;
  for (const double v : values)
    sq += (v - s.mean) * (v - s.mean);
  s.stddev = n > 1 ? std::sqrt(sq / static_cast<double>(n - 1)) : 0.0;
  return s;
}

std::string stats_csv_header() {
  return "generation,evaluations,best,mean,median,worst,stddev,unique_genomes,best_so_far,top3_"
         "mean\n";
}

namespace {
void append_integer(std::string& out, std::uint64_t v) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}
}  // namespace

void append_stats_csv_row(std::string& out, const generation_stats& s) {
  append_integer(out, s.generation);
  out += ',';
  append_integer(out, s.evaluations);
  for (const double v : {s.best, s.mean, s.median, s.worst, s.stddev}) {
    out += ',';
    append_double(out, v);
  }
  out += ',';
  append_integer(out, s.unique_genomes);
  out += ',';
  append_double(out, s.best_so_far);
  out += ',';
  append_double(out, s.top3_mean);
  out += '\n';
}

std::string stats_csv_row(const generation_stats& s) {
  std::string row;
  append_stats_csv_row(row, s);
  return row;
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
       {"best_so_far", num(s.best_so_far)},
       {"top3_mean", num(s.top3_mean)}};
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
  s.top3_mean =
      j.contains("top3_mean") ? from(j.at("top3_mean")) : std::numeric_limits<double>::quiet_NaN();
}

namespace {

// Continued fraction of the regularized incomplete beta function (modified Lentz), as in
// Numerical Recipes' betacf: converges fast for x < (a + 1) / (a + b + 2).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double md = static_cast<double>(m);
    const double m2 = 2.0 * md;
    double aa = md * (b - md) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + md) * (qab + md) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-16) break;
  }
  return h;
}

double regularized_incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

}  // namespace

double student_t_cdf(double t, double dof) {
  if (!(dof > 0.0)) throw std::invalid_argument("student_t_cdf: dof must be > 0");
  if (std::isnan(t)) return t;
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double x = dof / (dof + t * t);
  const double tail = 0.5 * regularized_incomplete_beta(0.5 * dof, 0.5, x);
  return t > 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("student_t_quantile: p must be in (0, 1)");
  if (!(dof > 0.0)) throw std::invalid_argument("student_t_quantile: dof must be > 0");
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -student_t_quantile(1.0 - p, dof);
  // Bisection: slow but exact to the last bit and the same on every run.
  double lo = 0.0, hi = 1.0;
  while (student_t_cdf(hi, dof) < p && hi < 1e300)
    hi *= 2.0;
  for (int i = 0; i < 2000; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return hi;
}

confidence_interval mean_confidence_interval(const std::vector<double>& values, double level) {
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument("mean_confidence_interval: level must be in (0, 1)");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  confidence_interval ci;
  ci.mean = ci.sd = ci.half_width = ci.low = ci.high = nan;
  double sum = 0.0;
  for (const double v : values)
    if (!std::isnan(v)) {
      sum += v;
      ++ci.n;
    }
  if (ci.n == 0) return ci;
  const double n = static_cast<double>(ci.n);
  ci.mean = sum / n;
  if (ci.n < 2) return ci;
  double sq = 0.0;
  for (const double v : values)
    if (!std::isnan(v)) sq += (v - ci.mean) * (v - ci.mean);
  ci.sd = std::sqrt(sq / (n - 1.0));
  const double t = student_t_quantile(1.0 - 0.5 * (1.0 - level), n - 1.0);
  ci.half_width = t * ci.sd / std::sqrt(n);
  ci.low = ci.mean - ci.half_width;
  ci.high = ci.mean + ci.half_width;
  return ci;
}

}  // namespace gnp

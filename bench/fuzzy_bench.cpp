// Fuzzy inference speed: our compiled engine and interpreted engine against fuzzylite 6's
// Engine::process() on the same system and the same seeded inputs, in one binary.
//
//   gnp_bench_fuzzy --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Each iteration evaluates one input point; the points cycle through 4096 seeded uniform draws
// over the input ranges. The `max_abs_diff` counter is the largest difference between our compiled
// engine and fuzzylite over all those points.
//
// BM_aggregate_centroid_* measure the output stage alone, the Maximum of the Minimum-clipped
// output terms over the 100 centroid samples and the centroid, for the clip degrees of the same
// points: `loop` sums the samples in order (fuzzylite's and the interpreted engine's order, and
// bits); `lanes` sums them in four partial sums, sample i in sum i % 4, added as (0 + 2) + (1 + 3)
// (the compiled engine's order, which it runs on the activated terms' samples only); `eigen` uses
// Eigen arrays (vectorised reductions in Eigen's own order). For the last two `bit_mismatch` is
// the share of points whose centroid differs in any bit from the in-order loop's, `max_abs_diff`
// the largest difference.

#include <benchmark/benchmark.h>

#include <fl/Headers.h>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "fuzzy/compiled_engine.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/fll.hpp"

namespace {

const std::string ballpursuit =
    std::string(GNP_SOURCE_DIR) + "/tests/data/fuzzy/ballpursuit_res100.fll";
constexpr std::size_t point_count = 4096;

std::vector<double> seeded_points(const gnp::fuzzy::system& s) {
  gnp::rng r = gnp::rng::stream(2026, {gnp::tag("fuzzy-bench")});
  std::vector<double> points;
  points.reserve(point_count * s.inputs.size());
  for (std::size_t p = 0; p < point_count; ++p)
    for (const auto& v : s.inputs)
      points.push_back(r.uniform(v.minimum, v.maximum));
  return points;
}

std::unique_ptr<fl::Engine> load_fuzzylite(const std::string& path) {
  fl::FllImporter importer;
  return std::unique_ptr<fl::Engine>(importer.fromFile(path));
}

void BM_fuzzylite_process(benchmark::State& state) {
  const auto system = gnp::fuzzy::read_fll_file(ballpursuit);
  const auto points = seeded_points(system);
  auto engine = load_fuzzylite(ballpursuit);
  const std::size_t k = system.inputs.size();
  std::vector<fl::InputVariable*> inputs;
  for (std::size_t i = 0; i < k; ++i)
    inputs.push_back(engine->getInputVariable(i));
  fl::OutputVariable* output = engine->getOutputVariable(0);
  std::size_t p = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < k; ++i)
      inputs[i]->setValue(points[p * k + i]);
    engine->process();
    benchmark::DoNotOptimize(output->getValue());
    if (++p == point_count) p = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_fuzzylite_process);

void BM_gnp_compiled_process(benchmark::State& state) {
  const auto system = gnp::fuzzy::read_fll_file(ballpursuit);
  const auto points = seeded_points(system);
  const gnp::fuzzy::compiled_engine engine(system);
  auto st = engine.make_state();
  const std::size_t k = system.inputs.size();
  double out[8] = {};

  // How far from fuzzylite, over every point (not timed).
  auto reference = load_fuzzylite(ballpursuit);
  double max_diff = 0.0;
  for (std::size_t q = 0; q < point_count; ++q) {
    for (std::size_t i = 0; i < k; ++i)
      reference->getInputVariable(i)->setValue(points[q * k + i]);
    reference->process();
    engine.process(st, &points[q * k], out);
    const double ref = reference->getOutputVariable(0)->getValue();
    if (!(std::isnan(ref) && std::isnan(out[0])))
      max_diff = std::max(max_diff, std::abs(out[0] - ref));
  }
  st.restart();

  std::size_t p = 0;
  for (auto _ : state) {
    engine.process(st, &points[p * k], out);
    benchmark::DoNotOptimize(out[0]);
    if (++p == point_count) p = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["max_abs_diff"] = max_diff;
}
BENCHMARK(BM_gnp_compiled_process);

void BM_gnp_interpreted_process(benchmark::State& state) {
  const auto system = gnp::fuzzy::read_fll_file(ballpursuit);
  const auto points = seeded_points(system);
  gnp::fuzzy::engine engine(system);
  const std::size_t k = system.inputs.size();
  std::size_t p = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < k; ++i)
      engine.set_input(i, points[p * k + i]);
    engine.process();
    benchmark::DoNotOptimize(engine.output(0));
    if (++p == point_count) p = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_gnp_interpreted_process);

constexpr int out_terms = 7;
constexpr int samples = 100;

/// The sampled output terms (rows), the sample points and, per point, each term's clip degree
/// (the largest degree of the rules concluding it: Minimum conjunction, Maximum aggregation).
struct output_stage {
  std::vector<double> rows;  ///< out_terms x samples
  std::vector<double> xs;    ///< samples
  std::vector<double> clip;  ///< point_count x out_terms
};

const output_stage& stage() {
  static const output_stage st = [] {
    const auto system = gnp::fuzzy::read_fll_file(ballpursuit);
    const auto points = seeded_points(system);
    const auto& out = system.outputs[0];
    output_stage r;
    const double dx = (out.maximum - out.minimum) / samples;
    for (int i = 0; i < samples; ++i)
      r.xs.push_back(out.minimum + (i + 0.5) * dx);
    for (int t = 0; t < out_terms; ++t)
      for (int i = 0; i < samples; ++i)
        r.rows.push_back(out.terms[t].membership(r.xs[i]));
    const auto& block = system.rule_blocks[0];
    for (std::size_t p = 0; p < point_count; ++p) {
      double d[out_terms] = {};
      for (const auto& rule : block.rules) {
        double degree = 1.0;
        for (const auto& tok : rule.condition) {
          if (tok.kind != gnp::fuzzy::condition_token::type::proposition) continue;
          const auto& v = system.inputs[tok.prop.variable];
          degree = std::min(degree,
                            v.terms[tok.prop.term].membership(points[p * 2 + tok.prop.variable]));
        }
        const std::size_t t = rule.conclusions[0].term;
        if (degree > 1e-6) d[t] = std::max(d[t], degree);
      }
      r.clip.insert(r.clip.end(), d, d + out_terms);
    }
    return r;
  }();
  return st;
}

double centroid_loop(const output_stage& s, const double* d) {
  double area = 0.0, xcentroid = 0.0;
  for (int i = 0; i < samples; ++i) {
    double m = 0.0;
    for (int t = 0; t < out_terms; ++t) {
      const double y = std::min(s.rows[t * samples + i], d[t]);
      m = m > y ? m : y;
    }
    xcentroid += m * s.xs[i];
    area += m;
  }
  return xcentroid / area;
}

double centroid_lanes(const output_stage& s, const double* d) {
  static_assert(samples % 4 == 0);
  double area[4] = {}, xcentroid[4] = {};
  for (int i = 0; i < samples; i += 4)
    for (int l = 0; l < 4; ++l) {
      double m = 0.0;
      for (int t = 0; t < out_terms; ++t) {
        const double y = std::min(s.rows[t * samples + i + l], d[t]);
        m = m > y ? m : y;
      }
      xcentroid[l] += m * s.xs[i + l];
      area[l] += m;
    }
  return ((xcentroid[0] + xcentroid[2]) + (xcentroid[1] + xcentroid[3])) /
         ((area[0] + area[2]) + (area[1] + area[3]));
}

/// The share of points whose centroid differs in any bit from the in-order loop's, and the
/// largest difference.
template <class F>
void count_mismatches(benchmark::State& state, const output_stage& s, F centroid) {
  double max_diff = 0.0;
  std::size_t mismatches = 0;
  for (std::size_t q = 0; q < point_count; ++q) {
    const double a = centroid_loop(s, &s.clip[q * out_terms]);
    const double b = centroid(q);
    if (std::isnan(a) && std::isnan(b)) continue;
    if (a != b) ++mismatches;
    max_diff = std::max(max_diff, std::abs(a - b));
  }
  state.counters["max_abs_diff"] = max_diff;
  state.counters["bit_mismatch"] = static_cast<double>(mismatches) / point_count;
}

using eigen_rows = Eigen::Array<double, out_terms, samples, Eigen::RowMajor>;
using eigen_samples = Eigen::Array<double, 1, samples>;
using eigen_clip = Eigen::Array<double, out_terms, 1>;

double centroid_eigen(const eigen_rows& rows, const eigen_samples& xs, const eigen_clip& d) {
  const eigen_samples mu = rows.min(d.replicate<1, samples>()).colwise().maxCoeff();
  return (mu * xs).sum() / mu.sum();
}

void BM_aggregate_centroid_loop(benchmark::State& state) {
  const output_stage& s = stage();
  std::size_t p = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(centroid_loop(s, &s.clip[p * out_terms]));
    if (++p == point_count) p = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_aggregate_centroid_loop);

void BM_aggregate_centroid_lanes(benchmark::State& state) {
  const output_stage& s = stage();
  std::size_t p = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(centroid_lanes(s, &s.clip[p * out_terms]));
    if (++p == point_count) p = 0;
  }
  state.SetItemsProcessed(state.iterations());
  count_mismatches(state, s,
                   [&s](std::size_t q) { return centroid_lanes(s, &s.clip[q * out_terms]); });
}
BENCHMARK(BM_aggregate_centroid_lanes);

void BM_aggregate_centroid_eigen(benchmark::State& state) {
  const output_stage& s = stage();
  const eigen_rows rows = Eigen::Map<const eigen_rows>(s.rows.data());
  const eigen_samples xs = Eigen::Map<const eigen_samples>(s.xs.data());
  std::vector<eigen_clip> clips(point_count);
  for (std::size_t q = 0; q < point_count; ++q)
    clips[q] = Eigen::Map<const eigen_clip>(&s.clip[q * out_terms]);
  std::size_t p = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(centroid_eigen(rows, xs, clips[p]));
    if (++p == point_count) p = 0;
  }
  state.SetItemsProcessed(state.iterations());
  count_mismatches(state, s, [&](std::size_t q) { return centroid_eigen(rows, xs, clips[q]); });
}
BENCHMARK(BM_aggregate_centroid_eigen);

}  // namespace

BENCHMARK_MAIN();

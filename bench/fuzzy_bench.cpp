// Fuzzy inference speed: our compiled engine and interpreted engine against fuzzylite 6's
// Engine::process() on the same system and the same seeded inputs, in one binary.
//
//   gnp_bench_fuzzy --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Each iteration evaluates one input point; the points cycle through 4096 seeded uniform draws
// over the input ranges. The `max_abs_diff` counter is the largest difference between our compiled
// engine and fuzzylite over all those points.

#include <benchmark/benchmark.h>

#include <fl/Headers.h>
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

}  // namespace

BENCHMARK_MAIN();

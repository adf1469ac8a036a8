// `gnp bench --suite fuzzy`: nanoseconds per inference of the compiled and the interpreted engine
// on the ball-pursuit steering system (angle 7 terms x distance 5 terms, 35 rules, Centroid 100).
// The comparison with fuzzylite itself lives in bench/fuzzy_bench.cpp (gnp_bench_fuzzy), since
// the library does not link fuzzylite.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "core/bench_suite.hpp"
#include "core/rng.hpp"
#include "fuzzy/compiled_engine.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/fll.hpp"

namespace gnp::fuzzy {
namespace {

using clock_type = std::chrono::steady_clock;

// The same system as tests/data/fuzzy/ballpursuit_res100.fll.
const char* const ballpursuit_fll = R"(Engine: BallPursuit
InputVariable: angle
  range: -180 180
  term: NL Triangle -240 -180 -120
  term: NM Triangle -180 -120 -60
  term: NS Triangle -120 -60 0
  term: ZE Triangle -60 0 60
  term: PS Triangle 0 60 120
  term: PM Triangle 60 120 180
  term: PL Triangle 120 180 240
InputVariable: distance
  range: 0 200
  term: VN Triangle -50 0 50
  term: N Triangle 0 50 100
  term: M Triangle 50 100 150
  term: F Triangle 100 150 200
  term: VF Triangle 150 200 250
OutputVariable: steering
  range: -30 30
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  term: NL Triangle -40 -30 -20
  term: NM Triangle -30 -20 -10
  term: NS Triangle -20 -10 0
  term: ZE Triangle -10 0 10
  term: PS Triangle 0 10 20
  term: PM Triangle 10 20 30
  term: PL Triangle 20 30 40
RuleBlock: rules
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
)";

const char* const rule_table[7][5] = {
    {"NL", "NL", "NM", "NM", "NS"}, {"NL", "NM", "NM", "NS", "NS"}, {"NM", "NS", "NS", "NS", "ZE"},
    {"ZE", "ZE", "ZE", "ZE", "ZE"}, {"PM", "PS", "PS", "PS", "ZE"}, {"PL", "PM", "PM", "PS", "PS"},
    {"PL", "PL", "PM", "PM", "PS"}};

fuzzy::system ballpursuit() {
  std::string text = ballpursuit_fll;
  const char* angle[7] = {"NL", "NM", "NS", "ZE", "PS", "PM", "PL"};
  const char* distance[5] = {"VN", "N", "M", "F", "VF"};
  for (int a = 0; a < 7; ++a)
    for (int d = 0; d < 5; ++d)
      text += std::string("  rule: if angle is ") + angle[a] + " and distance is " + distance[d] +
              " then steering is " + rule_table[a][d] + "\n";
  return parse_fll(text, "ballpursuit");
}

template <class Call>
double ns_per_call(Call&& call, std::size_t points, double min_seconds, double& sink) {
  std::size_t calls = 0;
  const auto start = clock_type::now();
  double elapsed = 0.0;
  do {
    for (std::size_t p = 0; p < points; ++p)
      sink += call(p);
    calls += points;
    elapsed = std::chrono::duration<double>(clock_type::now() - start).count();
  } while (elapsed < min_seconds);
  return 1e9 * elapsed / static_cast<double>(calls);
}

nlohmann::json run_suite(const bench_options& opt, std::ostream& table) {
  const fuzzy::system s = ballpursuit();
  const compiled_engine fast(s);
  auto st = fast.make_state();
  engine slow(s);
  constexpr std::size_t points = 4096;
  rng r = rng::stream(2026, {tag("fuzzy-bench")});
  std::vector<double> in;
  for (std::size_t p = 0; p < points; ++p) {
    in.push_back(r.uniform(-180.0, 180.0));
    in.push_back(r.uniform(0.0, 200.0));
  }
  const double min_seconds = opt.quick ? 0.01 : std::max(0.2, opt.min_seconds / 2);
  const int repetitions = opt.quick ? 1 : std::max(1, opt.repetitions);
  double sink = 0.0;
  double out = 0.0;
  auto compiled_call = [&](std::size_t p) {
    fast.process(st, &in[2 * p], &out);
    return out;
  };
  auto interpreted_call = [&](std::size_t p) {
    slow.set_input(0, in[2 * p]);
    slow.set_input(1, in[2 * p + 1]);
    slow.process();
    return slow.output(0);
  };
  std::vector<double> compiled, interpreted;
  for (int rep = 0; rep < repetitions; ++rep) {
    compiled.push_back(ns_per_call(compiled_call, points, min_seconds, sink));
    interpreted.push_back(ns_per_call(interpreted_call, points, min_seconds, sink));
  }
  char line[160];
  std::snprintf(line, sizeof line, "%-22s %14s %14s\n", "engine", "ns/call median", "ns/call min");
  table << line;
  const double cm = median(compiled), cmin = *std::min_element(compiled.begin(), compiled.end());
  const double im = median(interpreted),
               imin = *std::min_element(interpreted.begin(), interpreted.end());
  std::snprintf(line, sizeof line, "%-22s %14.1f %14.1f\n", "compiled_engine", cm, cmin);
  table << line;
  std::snprintf(line, sizeof line, "%-22s %14.1f %14.1f\n", "engine (interpreted)", im, imin);
  table << line;
  table << "(fuzzylite's Engine::process() on the same system: see gnp_bench_fuzzy)\n";
  return {{"suite", "fuzzy"},
          {"system", "ballpursuit_res100"},
          {"points", points},
          {"repetitions", repetitions},
          {"compiled_ns_per_call_median", cm},
          {"compiled_ns_per_call_min", cmin},
          {"interpreted_ns_per_call_median", im},
          {"interpreted_ns_per_call_min", imin},
          {"checksum", sink}};
}

[[maybe_unused]] const bool fuzzy_bench_suite_registered = [] {
  add_bench_suite({"fuzzy",
                   "ns per inference of the compiled and interpreted fuzzy engines (ball pursuit)",
                   run_suite});
  return true;
}();

}  // namespace
}  // namespace gnp::fuzzy

#include "fuzzy/engine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/error.hpp"
#include "fuzzy/fll.hpp"
#include "tests/fuzzy/oracle.hpp"

namespace gnp::fuzzy {
namespace {

// Evaluates `rows` in order (no restart between rows, like fuzzylite) and compares every output
// with the reference file's output columns.
void expect_matches(engine& e, const std::vector<std::vector<double>>& rows, const test::fld& ref,
                    const std::string& label) {
  const fuzzy::system& s = e.definition();
  ASSERT_EQ(ref.rows.size(), rows.size()) << label;
  const std::size_t k = s.inputs.size();
  int failures = 0;
  for (std::size_t r = 0; r < rows.size() && failures < 10; ++r) {
    ASSERT_EQ(ref.rows[r].size(), k + s.outputs.size()) << label << " row " << r;
    for (std::size_t i = 0; i < k; ++i) {
      EXPECT_NEAR(ref.rows[r][i], rows[r][i], 1e-8 * (1 + std::abs(rows[r][i])));
      e.set_input(i, rows[r][i]);
    }
    e.process();
    for (std::size_t o = 0; o < s.outputs.size(); ++o) {
      const auto result =
          test::close(e.output(o), ref.rows[r][k + o], s.outputs[o].maximum - s.outputs[o].minimum);
      if (!result) {
        ++failures;
        ADD_FAILURE() << label << " row " << r << " output " << s.outputs[o].name << ": "
                      << result.message();
      }
    }
  }
}

TEST(EngineOracle, EverySystemMatchesFuzzyliteOnItsGrid) {
  ASSERT_TRUE(test::fuzzylite_available());
  const auto dir = test::temp_dir("engine");
  const auto systems = test::oracle_systems();
  ASSERT_GE(systems.size(), 8u);
  for (const auto& path : systems) {
    SCOPED_TRACE(path.filename().string());
    engine e(read_fll_file(path.string()));
    const int n = test::grid_values(e.input_count());
    const test::fld ref = test::fuzzylite_grid(path, n, dir);
    ASSERT_EQ(ref.header.size(), e.input_count() + e.output_count());
    for (std::size_t i = 0; i < e.input_count(); ++i)
      EXPECT_EQ(ref.header[i], e.definition().inputs[i].name);
    expect_matches(e, test::grid(e.definition(), n), ref, path.filename().string() + " grid");
  }
}

TEST(EngineOracle, EverySystemMatchesFuzzyliteOnRandomRowsBeyondTheRanges) {
  ASSERT_TRUE(test::fuzzylite_available());
  const auto dir = test::temp_dir("engine_rows");
  for (const auto& path : test::oracle_systems()) {
    SCOPED_TRACE(path.filename().string());
    engine e(read_fll_file(path.string()));
    const auto rows = test::random_inputs(e.definition(), 400, 20261212);
    const test::fld ref = test::fuzzylite_rows(path, rows, dir);
    expect_matches(e, rows, ref, path.filename().string() + " rows");
  }
}

std::vector<std::vector<double>> run_engine(const fuzzy::system& s,
                                            const std::vector<std::vector<double>>& rows) {
  engine e(s);
  std::vector<std::vector<double>> out;
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      e.set_input(i, row[i]);
    e.process();
    out.emplace_back(e.output_count());
    for (std::size_t o = 0; o < e.output_count(); ++o)
      out.back()[o] = e.output(o);
  }
  return out;
}

TEST(EngineOracle, FuzzylitesExampleSuiteMatchesOrIsRefusedByBoth) {
  const auto examples = test::fuzzylite_examples();
  if (examples.empty()) GTEST_SKIP() << "the fuzzylite package (its examples) is not installed";
  ASSERT_TRUE(test::fuzzylite_available());
  const auto dir = test::temp_dir("engine_suite");
  for (const auto& line :
       test::check_suite(examples, "/usr/share/doc/fuzzylite/examples", run_engine, dir))
    std::cout << "  example " << line << "\n";
  for (const auto& line :
       test::check_suite(test::refused_systems(), test::data_dir(), run_engine, dir))
    std::cout << "  case " << line << "\n";
}

const char* const small_system = R"(Engine: small
InputVariable: x
  range: 0 10
  lock-range: true
  term: low Triangle 0 0 5
  term: high Triangle 5 10 10
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  lock-previous: true
  term: small Triangle 0 0.25 0.5
  term: large Triangle 0.5 0.75 1
RuleBlock:
  conjunction: Minimum
  implication: Minimum
  rule: if x is low then y is small
  rule: if x is high then y is large
)";

TEST(Engine, HedgesOfAConclusionCarryOnToTheFollowingConclusions) {
  engine e(read_fll_file((test::data_dir() / "hedged_conclusions.fll").string()));
  e.set_input("food", 5.0);
  e.set_input("service", 1.0);
  e.process();
  // Rule 1 fires at 0.5: `cheap is very low` takes 0.25, the disabled `off is very low` is
  // skipped hedge and all, and `generous is low` gets the 0.25 very left, not 0.5; rules 2 and 4
  // fire at 0.5 with no hedge before generous. fuzzylite gives 14 and 16 (15 with 0.5).
  const std::size_t generous = e.output_index("generous");
  ASSERT_EQ(e.activations(generous).size(), 3u);
  EXPECT_EQ(e.activations(generous)[0].degree, 0.25);
  EXPECT_EQ(e.activations(generous)[1].degree, 0.5);
  EXPECT_DOUBLE_EQ(e.output("cheap"), 14.0);
  EXPECT_DOUBLE_EQ(e.output("generous"), 16.0);
  // The Mamdani output's `somewhat low` starts from that 0.25 too: sqrt(0.25).
  const std::size_t shaped = e.output_index("shaped");
  EXPECT_EQ(e.activations(shaped)[0].degree, 0.5);
}

TEST(Engine, FunctionTermsReadInputsAndTheOutputsAsTheyStand) {
  engine e(read_fll_file((test::data_dir() / "function_terms.fll").string()));
  e.set_input("a", 1.0);
  e.set_input("b", -0.5);
  e.set_input("c", 0.5);
  e.process();
  // a is low to 0.8 (max(0, 1 - x / 5)), b is neg to 0.5 (Ramp): rule 1 at 0.5; b is not pos;
  // a is not high nor mid: sugeno is lin alone, 2 a - b.
  ASSERT_EQ(e.activations(e.output_index("sugeno")).size(), 1u);
  EXPECT_EQ(e.activations(e.output_index("sugeno"))[0].degree, 0.5);
  EXPECT_DOUBLE_EQ(e.output("sugeno"), 2.5);
  // mixed is a WeightedSum of `flat` (2) at c is follows, (1 - c) since sugeno had a value (NaN
  // equals NaN too), and of `back` at `b is near_a` and at `very` any_c (1), where back reads
  // sugeno and shaped as they are after this call's defuzzification.
  const double shaped = e.output("shaped");
  const double back = 2.5 - shaped * 10 + 1;  // round(a) is 1
  const double near_a = std::exp(-((-0.5 - 0.1) * (-0.5 - 0.1)) / 0.1);
  EXPECT_NEAR(e.output("mixed"), near_a * back + 0.5 * 2.0 + 1.0 * back, 1e-12);
}

TEST(Engine, NamesInputsAndOutputs) {
  engine e(parse_fll(small_system));
  EXPECT_EQ(e.input_index("x"), 0u);
  EXPECT_EQ(e.output_index("y"), 0u);
  EXPECT_THROW(e.input_index("z"), input_error);
  e.set_input("x", 1.0);
  e.process();
  EXPECT_LT(e.output("y"), 0.5);
  e.set_input("x", 9.0);
  e.process();
  EXPECT_GT(e.output("y"), 0.5);
}

TEST(Engine, LockRangeClipsInputs) {
  engine e(parse_fll(small_system));
  e.set_input(0, 25.0);
  EXPECT_EQ(e.input(0), 10.0);
  e.set_input(0, -3.0);
  EXPECT_EQ(e.input(0), 0.0);
}

TEST(Engine, LockPreviousKeepsTheLastValueUntilRestart) {
  engine e(parse_fll(small_system));
  e.set_input(0, 9.0);
  e.process();
  const double fired = e.output(0);
  EXPECT_FALSE(std::isnan(fired));
  e.set_input(0, std::nan(""));
  e.process();
  EXPECT_TRUE(e.activations(0).empty());
  EXPECT_EQ(e.output(0), fired);
  e.restart();
  EXPECT_TRUE(std::isnan(e.output(0)));
  e.set_input(0, std::nan(""));
  e.process();
  EXPECT_TRUE(std::isnan(e.output(0)));
}

TEST(Engine, RecordsActivationsInRuleOrder) {
  engine e(parse_fll(small_system));
  e.set_input(0, 5.0 - 1.0);
  e.process();
  ASSERT_EQ(e.activations(0).size(), 1u);
  EXPECT_EQ(e.activations(0)[0].term, 0u);
  EXPECT_NEAR(e.activations(0)[0].degree, 0.2, 1e-12);
}

}  // namespace
}  // namespace gnp::fuzzy

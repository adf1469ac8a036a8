#include "fuzzy/compiled_engine.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <thread>

#include "fuzzy/engine.hpp"
#include "fuzzy/fll.hpp"
#include "tests/fuzzy/oracle.hpp"

namespace gnp::fuzzy {
namespace {

::testing::AssertionResult same(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return ::testing::AssertionSuccess();
  if (std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << format_number(a) << " != " << format_number(b);
}

TEST(CompiledEngine, MatchesTheInterpretedEngineOnEverySystem) {
  for (const auto& path : test::oracle_systems()) {
    SCOPED_TRACE(path.filename().string());
    const fuzzy::system s = read_fll_file(path.string());
    engine slow(s);
    const compiled_engine fast(s);
    auto st = fast.make_state();
    auto rows = test::grid(s, test::grid_values(s.inputs.size(), 1500));
    const auto extra = test::random_inputs(s, 1500, 7);
    rows.insert(rows.end(), extra.begin(), extra.end());
    // NaN inputs fire no rule on them (and take the engines off their sparse paths).
    for (std::size_t r = 0; r < rows.size(); r += 37)
      rows[r][r % rows[r].size()] = std::nan("");
    std::vector<double> out(fast.output_count());
    int failures = 0;
    for (std::size_t r = 0; r < rows.size() && failures < 10; ++r) {
      for (std::size_t i = 0; i < rows[r].size(); ++i)
        slow.set_input(i, rows[r][i]);
      slow.process();
      fast.process(st, rows[r], out);
      for (std::size_t o = 0; o < out.size(); ++o) {
        const auto ok = same(out[o], slow.output(o));
        if (!ok) {
          ++failures;
          ADD_FAILURE() << "row " << r << " output " << s.outputs[o].name << ": " << ok.message();
        }
      }
    }
  }
}

TEST(CompiledEngineOracle, EverySystemMatchesFuzzylite) {
  ASSERT_TRUE(test::fuzzylite_available());
  const auto dir = test::temp_dir("compiled");
  for (const auto& path : test::oracle_systems()) {
    SCOPED_TRACE(path.filename().string());
    const fuzzy::system s = read_fll_file(path.string());
    const compiled_engine fast(s);
    auto st = fast.make_state();
    const auto rows = test::random_inputs(s, 300, 99);
    const test::fld ref = test::fuzzylite_rows(path, rows, dir);
    ASSERT_EQ(ref.rows.size(), rows.size());
    std::vector<double> out(fast.output_count());
    const std::size_t k = s.inputs.size();
    for (std::size_t r = 0; r < rows.size(); ++r) {
      fast.process(st, rows[r], out);
      for (std::size_t o = 0; o < out.size(); ++o)
        ASSERT_TRUE(
            test::close(out[o], ref.rows[r][k + o], s.outputs[o].maximum - s.outputs[o].minimum))
            << "row " << r << " output " << s.outputs[o].name;
    }
  }
}

TEST(CompiledEngine, HedgesOfAConclusionCarryOnToTheFollowingConclusions) {
  const compiled_engine fast(read_fll_file((test::data_dir() / "hedged_conclusions.fll").string()));
  auto st = fast.make_state();
  const double in[2] = {5.0, 1.0};
  double out[4];
  fast.process(st, in, out);
  // cheap, off (disabled), generous, shaped: see the interpreted engine's test.
  EXPECT_DOUBLE_EQ(out[0], 14.0);
  EXPECT_TRUE(std::isnan(out[1]));
  EXPECT_DOUBLE_EQ(out[2], 16.0);
}

TEST(CompiledEngine, SharedBetweenThreadsWithFunctionTermsGivesEachStateItsOwnOutputs) {
  const fuzzy::system s = read_fll_file((test::data_dir() / "function_terms.fll").string());
  const compiled_engine fast(s);
  const auto rows = test::random_inputs(s, 400, 5);
  auto run = [&](std::vector<double>& results) {
    auto st = fast.make_state();
    std::vector<double> out(fast.output_count());
    for (const auto& row : rows) {
      fast.process(st, row, out);
      results.insert(results.end(), out.begin(), out.end());
    }
  };
  std::vector<double> alone;
  run(alone);
  std::vector<std::vector<double>> results(3);
  std::vector<std::thread> threads;
  for (auto& r : results)
    threads.emplace_back([&run, &r] { run(r); });
  for (auto& t : threads)
    t.join();
  for (const auto& r : results) {
    ASSERT_EQ(r.size(), alone.size());
    for (std::size_t k = 0; k < r.size(); ++k)
      ASSERT_TRUE(same(r[k], alone[k])) << k;
  }
}

std::vector<std::vector<double>> run_compiled(const fuzzy::system& s,
                                              const std::vector<std::vector<double>>& rows) {
  const compiled_engine fast(s);
  auto st = fast.make_state();
  std::vector<std::vector<double>> out;
  for (const auto& row : rows) {
    out.emplace_back(fast.output_count());
    fast.process(st, row, out.back());
  }
  return out;
}

TEST(CompiledEngineOracle, FuzzylitesExampleSuiteMatchesOrIsRefusedByBoth) {
  const auto examples = test::fuzzylite_examples();
  if (examples.empty()) GTEST_SKIP() << "the fuzzylite package (its examples) is not installed";
  ASSERT_TRUE(test::fuzzylite_available());
  const auto dir = test::temp_dir("compiled_suite");
  for (const auto& line :
       test::check_suite(examples, "/usr/share/doc/fuzzylite/examples", run_compiled, dir))
    std::cout << "  example " << line << "\n";
}

TEST(CompiledEngine, StatesAreIndependentAndRestartForgetsPreviousValues) {
  const fuzzy::system s = read_fll_file((test::data_dir() / "lock_previous.fll").string());
  const compiled_engine fast(s);
  auto a = fast.make_state();
  auto b = fast.make_state();
  std::vector<double> out_a(3), out_b(3);
  const double fire[2] = {1.0, 0.0};
  const double none[2] = {5.0, 0.9};
  fast.process(a, fire, out_a.data());
  EXPECT_FALSE(std::isnan(out_a[0]));
  fast.process(a, none, out_a.data());
  fast.process(b, none, out_b.data());
  EXPECT_FALSE(std::isnan(out_a[0])) << "lock-previous keeps the value of the previous call";
  EXPECT_TRUE(std::isnan(out_b[0])) << "a fresh state has no previous value";
  EXPECT_EQ(out_b[1], 0.25) << "alarm takes its default when no rule fires";
  a.restart();
  fast.process(a, none, out_a.data());
  EXPECT_TRUE(std::isnan(out_a[0]));
}

// The compiled engine sums a centroid's samples in partial sums (not in sample order as
// fuzzylite and the interpreted engine do): the results stay within the oracle's tolerance of the
// in-order sums, and an input gives the same bits however often, in whichever state and thread.
TEST(CompiledEngine, CentroidPartialSumsStayCloseToTheInOrderSumsAndRepeatBitForBit) {
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (const auto& path : test::oracle_systems()) {
    SCOPED_TRACE(path.filename().string());
    const fuzzy::system s = read_fll_file(path.string());
    engine slow(s);
    const compiled_engine fast(s);
    const auto rows = test::random_inputs(s, 5000, 11);
    const std::size_t no = fast.output_count();
    auto st = fast.make_state();
    std::vector<double> first(rows.size() * no), again(no);
    double worst = 0.0;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      for (std::size_t i = 0; i < rows[r].size(); ++i)
        slow.set_input(i, rows[r][i]);
      slow.process();
      auto before = st;
      fast.process(st, rows[r].data(), &first[r * no]);
      fast.process(before, rows[r].data(), again.data());
      for (std::size_t o = 0; o < no; ++o) {
        const double v = first[r * no + o], ref = slow.output(o);
        const double range = s.outputs[o].maximum - s.outputs[o].minimum;
        ASSERT_TRUE(test::close(v, ref, range)) << "row " << r << " output " << o;
        if (!std::isnan(v) && !std::isnan(ref))
          worst = std::max(worst, std::abs(v - ref) / std::max(range, 1e-300));
        ASSERT_EQ(bits(again[o]), bits(v)) << "row " << r << " output " << o << " (copied state)";
      }
    }
    EXPECT_LE(worst, 1e-12) << "the partial sums differ in the last bits only";

    bool previous = false;
    for (const auto& v : s.outputs)
      previous = previous || v.lock_previous;
    if (previous) continue;  // an output then depends on the calls before
    // Again in reverse order, and in other threads, each with its state.
    for (std::size_t r = rows.size(); r-- > 0;) {
      fast.process(st, rows[r].data(), again.data());
      for (std::size_t o = 0; o < no; ++o)
        ASSERT_EQ(bits(again[o]), bits(first[r * no + o])) << "row " << r << " output " << o;
    }
    std::vector<int> mismatches(2, 0);
    std::vector<std::thread> threads;
    for (int& m : mismatches)
      threads.emplace_back([&fast, &rows, &first, &bits, &m, no] {
        auto own = fast.make_state();
        std::vector<double> v(no);
        for (std::size_t r = 0; r < rows.size(); ++r) {
          fast.process(own, rows[r].data(), v.data());
          for (std::size_t o = 0; o < no; ++o)
            m += bits(v[o]) != bits(first[r * no + o]) ? 1 : 0;
        }
      });
    for (auto& t : threads)
      t.join();
    for (int m : mismatches)
      EXPECT_EQ(m, 0);
  }
}

TEST(CompiledEngine, BallPursuitSteersTowardsTheBall) {
  const compiled_engine fast(read_fll_file((test::data_dir() / "ballpursuit_res100.fll").string()));
  auto st = fast.make_state();
  double out = 0.0;
  const double left[2] = {-90.0, 100.0};
  fast.process(st, left, &out);
  EXPECT_LT(out, -5.0);
  const double right[2] = {90.0, 100.0};
  fast.process(st, right, &out);
  EXPECT_GT(out, 5.0);
  const double ahead[2] = {0.0, 100.0};
  fast.process(st, ahead, &out);
  EXPECT_NEAR(out, 0.0, 1e-9);
}

}  // namespace
}  // namespace gnp::fuzzy

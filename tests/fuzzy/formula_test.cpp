#include "fuzzy/formula.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace gnp::fuzzy {
namespace {

const std::vector<std::string> input_names{"a", "b"};
const std::vector<std::string> output_names{"y"};

double value(const std::string& text, double x = 0.0, std::vector<double> inputs = {1.0, 2.0},
             std::vector<double> outputs = {3.0}) {
  return formula(text, input_names, output_names).evaluate(x, inputs, outputs);
}

std::string refusal(const std::string& text) {
  try {
    formula f(text, input_names, output_names);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

// The expected values are fuzzylite 6's (fl::Function::evaluate on the same text).
TEST(Formula, FollowsFuzzylitesPrecedenceAndAssociativity) {
  EXPECT_EQ(value("2^3^2"), 512.0);
  EXPECT_EQ(value("~2^2"), 4.0);
  EXPECT_EQ(value("2^~1"), 0.5);
  EXPECT_EQ(value("2 * ~3 ^ 2"), 18.0);
  EXPECT_EQ(value("8/2/2"), 2.0);
  EXPECT_EQ(value("2-1-1"), 0.0);
  EXPECT_EQ(value("2+3*4"), 14.0);
  EXPECT_EQ(value("7%3"), 1.0);
  EXPECT_EQ(value("1 or 0 and 0"), 1.0);
  EXPECT_EQ(value("!1 + 1"), 1.0);
  EXPECT_EQ(value("~~3"), 3.0);
  EXPECT_EQ(value("(((1)))"), 1.0);
}

TEST(Formula, HasFuzzylitesFunctionsWithItsMeanings) {
  EXPECT_EQ(value("5 and 1"), 0.0);  // `and` is 1 only when both sides are 1
  EXPECT_EQ(value("0.9999999 and 1"), 1.0);
  EXPECT_EQ(value("!0.9999999"), 0.0);
  EXPECT_EQ(value("eq(1,1.0000001)"), 1.0);
  EXPECT_EQ(value("eq(nan,nan)"), 1.0);
  EXPECT_EQ(value("gt(inf,inf)"), 0.0);
  EXPECT_EQ(value("le(nan,1)"), 0.0);
  EXPECT_EQ(value("max(nan,1)"), 1.0);
  EXPECT_EQ(value("min(1,nan)"), 1.0);
  EXPECT_EQ(value("round(~2.5)"), -3.0);
  EXPECT_EQ(value("round(2.5)"), 3.0);
  EXPECT_TRUE(std::isnan(value("1 % 0")));
  EXPECT_EQ(value("pow(2,3) + fmod(7,3) + abs(~1) + fabs(~1)"), 11.0);
  EXPECT_DOUBLE_EQ(value("atan2(1,2)"), std::atan2(1.0, 2.0));
  EXPECT_DOUBLE_EQ(value("sin(1) + log1p(1) + acosh(2)"),
                   std::sin(1.0) + std::log1p(1.0) + std::acosh(2.0));
  EXPECT_EQ(value("1. + .5 + 1e3"), 1001.5);
  EXPECT_EQ(value("inf"), HUGE_VAL);
}

TEST(Formula, ReadsXAndTheVariablesByName) {
  EXPECT_EQ(value("x * 10 + a + b * y", 0.5), 5.0 + 1.0 + 6.0);
  const formula f("fabs(y - a) + x + a", input_names, output_names);
  ASSERT_EQ(f.variables().size(), 3u);
  EXPECT_EQ(f.variables()[0], (formula_variable{"y", formula_variable::source::output, 0}));
  EXPECT_EQ(f.variables()[1], (formula_variable{"a", formula_variable::source::input, 0}));
  EXPECT_EQ(f.variables()[2].from, formula_variable::source::x);
  // A variable with no value given reads NaN.
  EXPECT_TRUE(std::isnan(f.evaluate(0.0, {}, {})));
  EXPECT_EQ(f.text(), "fabs(y - a) + x + a");
}

TEST(Formula, RefusesWhatFuzzyliteRefusesSayingWhy) {
  // No unary minus in fuzzylite: `~` negates.
  EXPECT_NE(refusal("-a"), "accepted");
  EXPECT_NE(refusal("2*-a"), "accepted");
  EXPECT_EQ(refusal("zz+1"), "unknown variable 'zz'");
  // `1e-3` is `1e - 3` to fuzzylite, and `1e` is no number.
  EXPECT_EQ(refusal("1e-3"), "unknown variable '1e'");
  EXPECT_EQ(refusal("a<b"), "unknown variable 'a<b'");
  EXPECT_EQ(refusal("ln(a)"), "unknown variable 'ln'");
  EXPECT_NE(refusal("sin(a").find("muParser"), std::string::npos);
  EXPECT_NE(refusal("max(a,b,1)").find("Too many parameters"), std::string::npos);
  EXPECT_EQ(refusal("a , b"), "',' outside the arguments of a function");
  EXPECT_EQ(refusal(""), "empty formula");
  // Not supported although fuzzylite takes it: a function without parentheses.
  EXPECT_EQ(refusal("sin 1"), "expected '(' after the function 'sin'");
}

TEST(Formula, AMovedFromFormulaIsEmptyAndEvaluatesToNan) {
  formula f("x + 1", input_names, output_names);
  const formula taken = std::move(f);
  EXPECT_EQ(taken.evaluate(1.0, {}, {}), 2.0);
  EXPECT_EQ(f.text(), "");  // NOLINT(bugprone-use-after-move): what is checked
  EXPECT_TRUE(f.variables().empty());
  EXPECT_TRUE(std::isnan(f.evaluate(1.0, {}, {})));
}

TEST(Formula, CopiesAndThreadsEvaluateIndependentlyAndAlike) {
  const formula f("sin(x) * a + y", input_names, output_names);
  const formula copy = f;
  EXPECT_EQ(copy, f);
  std::vector<double> results(4 * 1000);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 1000; ++i) {
        const double x = 0.001 * i;
        const std::vector<double> in{static_cast<double>(t), 0.0};
        const std::vector<double> out{static_cast<double>(i)};
        results[t * 1000 + i] = (i % 2 ? copy : f).evaluate(x, in, out);
      }
    });
  for (auto& th : threads)
    th.join();
  for (int t = 0; t < 4; ++t)
    for (int i = 0; i < 1000; ++i)
      ASSERT_EQ(results[t * 1000 + i], std::sin(0.001 * i) * t + i) << t << " " << i;
}

}  // namespace
}  // namespace gnp::fuzzy

#include "fuzzy/system.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "fuzzy/fll.hpp"

namespace gnp::fuzzy {
namespace {

const char* const base = R"(Engine: e
InputVariable: x
  range: 0 1
  term: lo Triangle 0 0 1
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 10
  term: s Triangle 0 0 1
RuleBlock: r
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  rule: if x is lo and x is lo then y is s
)";

std::string why(const fuzzy::system& s) {
  try {
    validate(s);
  } catch (const input_error& e) {
    return e.what();
  }
  return "valid";
}

TEST(System, FindsVariables) {
  const fuzzy::system s = parse_fll(base);
  EXPECT_EQ(s.find_input("x"), 0u);
  EXPECT_EQ(s.find_output("y"), 0u);
  EXPECT_FALSE(s.find_input("y"));
  EXPECT_EQ(s.inputs[0].find_term("lo"), 0u);
  EXPECT_FALSE(s.outputs[0].find_term("lo"));
}

TEST(System, ValidationNamesTheProblem) {
  const fuzzy::system good = parse_fll(base);
  EXPECT_EQ(why(good), "valid");
  fuzzy::system s = good;
  s.rule_blocks[0].conjunction.reset();
  EXPECT_EQ(
      why(s),
      "RuleBlock r: conjunction: the rule 'if x is lo and x is lo then y is s' uses 'and' but "
      "the conjunction is none");
  s = good;
  s.outputs[0].defuzz->resolution = 0;
  EXPECT_EQ(why(s), "OutputVariable y: defuzzifier: resolution must be >= 1, got 0");
  s = good;
  s.outputs[0].aggregation.reset();
  EXPECT_EQ(why(s),
            "OutputVariable y: aggregation: Centroid needs an aggregation operator, got none");
  s = good;
  s.inputs.push_back(s.inputs[0]);
  EXPECT_EQ(why(s), "InputVariable x: variable defined twice");
  s = good;
  s.inputs[0].terms.push_back(s.inputs[0].terms[0]);
  EXPECT_EQ(why(s), "InputVariable x: term 'lo' defined twice");
  s = good;
  s.rule_blocks[0].activation = "Highest";
  EXPECT_EQ(why(s), "RuleBlock r: activation: only General is supported, got 'Highest'");
  s = good;
  s.outputs.clear();
  EXPECT_EQ(why(s), "Engine e: the system has no output variable");
}

}  // namespace
}  // namespace gnp::fuzzy

#include "fuzzy/rule.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "fuzzy/fll.hpp"

namespace gnp::fuzzy {
namespace {

const fuzzy::system& sys() {
  static const fuzzy::system s = parse_fll(R"(Engine: e
InputVariable: a
  range: 0 1
  term: lo Triangle 0 0 1
  term: hi Triangle 0 1 1
InputVariable: b
  range: 0 1
  term: lo Triangle 0 0 1
OutputVariable: y
  range: 0 1
  defuzzifier: Centroid 10
  term: s Triangle 0 0 1
  term: l Triangle 0 1 1
)");
  return s;
}

rule parse(const std::string& text) {
  return parse_rule(text, sys().inputs, sys().outputs);
}

std::string error(const std::string& text) {
  try {
    parse(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(Rule, AndBindsTighterThanOrAndParenthesesGroup) {
  using T = condition_token::type;
  const rule r = parse("if a is lo or a is hi and b is lo then y is s");
  ASSERT_EQ(r.condition.size(), 5u);
  EXPECT_EQ(r.condition[3].kind, T::and_op);
  EXPECT_EQ(r.condition[4].kind, T::or_op);
  const rule p = parse("if (a is lo or a is hi) and b is lo then y is s");
  EXPECT_EQ(p.condition[2].kind, T::or_op);
  EXPECT_EQ(p.condition[4].kind, T::and_op);
}

TEST(Rule, HedgesWeightsAndSeveralConclusions) {
  const rule r = parse("if a is not very hi then y is somewhat l and y is s with 0.25");
  EXPECT_EQ(r.weight, 0.25);
  ASSERT_EQ(r.condition.size(), 1u);
  EXPECT_EQ(r.condition[0].prop.hedges, (std::vector<hedge>{hedge::not_, hedge::very}));
  EXPECT_EQ(r.condition[0].prop.term, 1u);
  ASSERT_EQ(r.conclusions.size(), 2u);
  EXPECT_EQ(r.conclusions[0].hedges, (std::vector<hedge>{hedge::somewhat}));
  EXPECT_EQ(r.conclusions[1].term, 0u);
  const rule any = parse("if b is any then y is l");
  EXPECT_EQ(any.condition[0].prop.hedges, (std::vector<hedge>{hedge::any}));
  const rule chained = parse("if y is l then y is s");
  EXPECT_TRUE(chained.condition[0].prop.output);
}

TEST(Rule, ErrorsSayWhatWasExpected) {
  EXPECT_EQ(error("a is lo then y is s"), "expected a rule starting with 'if', got 'a'");
  EXPECT_EQ(error("if a is lo"), "expected 'then' in the rule");
  EXPECT_EQ(error("if c is lo then y is s"),
            "expected an input or output variable after 'if', got 'c'");
  EXPECT_EQ(error("if a lo then y is s"), "expected 'is' after 'a', got 'lo'");
  EXPECT_EQ(error("if a is mid then y is s"),
            "expected a hedge or a term of 'a' after 'is', got 'mid'");
  EXPECT_EQ(error("if a is lo then a is lo"), "expected an output variable after 'then', got 'a'");
  EXPECT_EQ(error("if a is lo then y is s with"),
            "expected a number (the rule's weight) after 'with'");
  EXPECT_EQ(error("if (a is lo then y is s"), "expected ')' after 'lo'");
  EXPECT_EQ(error("if a is lo b is lo then y is s"), "expected 'and', 'or' or 'then', got 'b'");
  EXPECT_EQ(error("if a is lo then y is s y is l"), "expected 'and' or 'with' after 's', got 'y'");
}

}  // namespace
}  // namespace gnp::fuzzy

#include "fuzzy/fll.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "fuzzy/engine.hpp"
#include "tests/fuzzy/oracle.hpp"

namespace gnp::fuzzy {
namespace {

std::string error_of(const std::string& text, const std::string& file = "bad.fll") {
  try {
    parse_fll(text, file);
  } catch (const input_error& e) {
    return e.what();
  }
  return "no error";
}

const std::string header = R"(Engine: e
InputVariable: x
  range: 0 1
  term: low Triangle 0 0 1
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 10
  term: small Triangle 0 0 1
)";

TEST(Fll, ReadsTheBallPursuitSystem) {
  const fuzzy::system s = read_fll_file((test::data_dir() / "ballpursuit_res100.fll").string());
  EXPECT_EQ(s.name, "BallPursuit");
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_EQ(s.inputs[0].name, "angle");
  EXPECT_EQ(s.inputs[0].minimum, -180.0);
  EXPECT_EQ(s.inputs[0].terms.size(), 7u);
  EXPECT_EQ(s.inputs[0].terms[0].kind(), term_kind::triangle);
  EXPECT_EQ(s.inputs[0].terms[0].parameters(), (std::vector<double>{-240, -180, -120}));
  ASSERT_EQ(s.outputs.size(), 1u);
  EXPECT_EQ(s.outputs[0].defuzz->kind, defuzzifier_kind::centroid);
  EXPECT_EQ(s.outputs[0].defuzz->resolution, 100);
  EXPECT_TRUE(std::isnan(s.outputs[0].default_value));
  ASSERT_EQ(s.rule_blocks.size(), 1u);
  EXPECT_EQ(s.rule_blocks[0].rules.size(), 35u);
  EXPECT_EQ(s.rule_blocks[0].conjunction, t_norm::minimum);
}

TEST(Fll, ReportsAMisspelledTermTypeWithFileAndLine) {
  const std::string text = header + "  term: NL Triangel 0 1 2\n";
  EXPECT_EQ(error_of(text), "bad.fll:10: expected a term type after 'term: NL', got 'Triangel'");
}

TEST(Fll, ReportsLineNumbersOfBadValues) {
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  range: 0 one\n"),
            "bad.fll:3: expected a number as the maximum of 'range:', got 'one'");
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n\n# comment\n  enabled: maybe\n"),
            "bad.fll:5: expected true or false after 'enabled:', got 'maybe'");
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  term: a Triangle 0 1\n"),
            "bad.fll:3: term 'a': Triangle needs 3 parameters (and an optional height), got 2");
  EXPECT_EQ(error_of("Engine: e\nwhat is this\n"),
            "bad.fll:2: expected 'key: value', got 'what is this'");
  EXPECT_EQ(error_of("Engine: e\n  range: 0 1\n"),
            "bad.fll:2: expected 'Engine:', 'InputVariable:', 'OutputVariable:' or 'RuleBlock:', "
            "got 'range:'");
  EXPECT_EQ(error_of(header + "  defuzzifier: Centroidd\n"),
            "bad.fll:10: expected a defuzzifier or none after 'defuzzifier:', got 'Centroidd'");
  EXPECT_EQ(error_of(header + "  aggregation: Max\n"),
            "bad.fll:10: expected an S-norm or none after 'aggregation:', got 'Max'");
}

TEST(Fll, ReportsBadRulesAtTheirLine) {
  const std::string text =
      header + "RuleBlock: r\n  conjunction: Minimum\n  implication: Minimum\n" +
      "  rule: if x is low then y is small\n" + "  rule: if x is medium then y is small\n";
  EXPECT_EQ(error_of(text),
            "bad.fll:14: expected a hedge or a term of 'x' after 'is', got 'medium' in 'rule: if x "
            "is medium then y is small'");
  EXPECT_NE(error_of(header + "RuleBlock: r\n  rule: if z is low then y is small\n"
                              "  implication: Minimum\n")
                .find("bad.fll:11: expected an input or output variable after 'if', got 'z'"),
            std::string::npos);
  EXPECT_NE(
      error_of(header + "RuleBlock: r\n  implication: Minimum\n  rule: if x is low then y is "
                        "small with heavy\n")
          .find("bad.fll:12: expected a number (the rule's weight) after 'with', got 'heavy'"),
      std::string::npos);
}

TEST(Fll, BoundsTheNestingOfParenthesesAndCutsWhatItEchoes) {
  const auto nested = [](int depth) {
    return header + "RuleBlock: r\n  conjunction: Minimum\n  implication: Minimum\n  rule: if " +
           std::string(static_cast<std::size_t>(depth), '(') + "x is low" +
           std::string(static_cast<std::size_t>(depth), ')') + " then y is small\n";
  };
  EXPECT_EQ(error_of(nested(64)), "no error");
  EXPECT_EQ(error_of(nested(65)).rfind("bad.fll:13: parentheses nested more than 64 deep in ", 0),
            0u);
  // 20,000 levels once exhausted the stack; the message shows a cut excerpt of the rule.
  const std::string deep = error_of(nested(20000));
  EXPECT_EQ(deep.rfind("bad.fll:13: parentheses nested more than 64 deep in ", 0), 0u);
  EXPECT_LT(deep.size(), 600u);
  EXPECT_NE(deep.find(" bytes in all)"), std::string::npos) << deep;
}

TEST(Fll, ValidationErrorsNameTheFileAndThePart) {
  EXPECT_EQ(
      error_of(header + "RuleBlock: r\n  implication: none\n  rule: if x is low then y is small\n"),
      "bad.fll: RuleBlock r: implication: the rule 'if x is low then y is small' concludes on "
      "'y', whose defuzzifier needs an implication, got none");
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  range: 1 0\nOutputVariable: y\n  term: a "
                     "Constant 1\n  defuzzifier: WeightedAverage\n"),
            "bad.fll: InputVariable x: range: expected minimum <= maximum, got 1 0");
}

TEST(Fll, RefusesABadFormulaNamingTheLineAndTheTerm) {
  EXPECT_EQ(error_of(header + "  term: f Function sin(x\n"),
            "bad.fll:10: term 'f': bad Function formula 'sin(x': muParser: Missing parenthesis");
  EXPECT_EQ(error_of(header + "  term: f Function ~x + zz\n"),
            "bad.fll:10: term 'f': bad Function formula '~x + zz': unknown variable 'zz'");
  EXPECT_EQ(error_of(header + "  term: f Function\n"),
            "bad.fll:10: term 'f': expected a formula after 'Function'");
}

TEST(Fll, AFormulaSeesOnlyTheVariablesDeclaredBeforeItsOwn) {
  // As fuzzylite's reader, which checks a formula before its variable joins the engine.
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  term: f Function x + y\n"
                     "OutputVariable: y\n  term: c Constant 1\n"),
            "bad.fll:3: term 'f': bad Function formula 'x + y': unknown variable 'y'");
  EXPECT_EQ(error_of(header + "  term: f Function y * 2\n"),
            "bad.fll:10: term 'f': bad Function formula 'y * 2': unknown variable 'y'");
  const fuzzy::system s = parse_fll(header + "  term: f Function (x + 1) * x\n");
  const term& f = s.outputs[0].terms[1];
  ASSERT_NE(f.function_formula(), nullptr);
  EXPECT_EQ(f.function_formula()->text(), "(x + 1) * x");
  EXPECT_NE(write_fll(s).find("  term: f Function (x + 1) * x\n"), std::string::npos);
}

TEST(Fll, MissingFileIsAnInputError) {
  EXPECT_THROW(read_fll_file("/nonexistent/system.fll"), input_error);
}

TEST(Fll, AcceptsFuzzylite5Keys) {
  const fuzzy::system s = parse_fll(header + "  accumulation: AlgebraicSum\n  lock-valid: true\n" +
                                    "RuleBlock: r\n  activation: AlgebraicProduct\n" +
                                    "  rule: if x is low then y is small\n");
  EXPECT_EQ(s.outputs[0].aggregation, s_norm::algebraic_sum);
  EXPECT_TRUE(s.outputs[0].lock_previous);
  EXPECT_EQ(s.rule_blocks[0].implication, t_norm::algebraic_product);
}

TEST(Fll, WriteThenReadGivesTheSameSystemForEveryTestSystem) {
  for (const auto& path : test::oracle_systems()) {
    SCOPED_TRACE(path.filename().string());
    const fuzzy::system s = read_fll_file(path.string());
    const std::string text = write_fll(s);
    const fuzzy::system back = parse_fll(text, "written.fll");
    EXPECT_EQ(back, s);
    EXPECT_EQ(write_fll(back), text);
  }
}

TEST(Fll, WrittenNumbersAreExact) {
  fuzzy::system s = parse_fll(header);
  s.inputs[0].terms[0] = term("low", term_kind::triangle, {0.1, 1.0 / 3.0, 0.7, 0.25});
  const fuzzy::system back = parse_fll(write_fll(s));
  EXPECT_EQ(back.inputs[0].terms[0].parameters()[1], 1.0 / 3.0);
  EXPECT_EQ(back.inputs[0].terms[0].height(), 0.25);
}

TEST(Fll, WrittenSystemEvaluatesLikeTheOriginal) {
  const fuzzy::system s = read_fll_file((test::data_dir() / "hedges.fll").string());
  engine a(s), b(parse_fll(write_fll(s)));
  for (double t = 0; t <= 40; t += 3.7)
    for (double h = 0; h <= 100; h += 11.3) {
      a.set_input(0, t);
      a.set_input(1, h);
      b.set_input(0, t);
      b.set_input(1, h);
      a.process();
      b.process();
      for (std::size_t o = 0; o < 2; ++o)
        EXPECT_EQ(std::isnan(a.output(o)), std::isnan(b.output(o)));
      if (!std::isnan(a.output(0))) {
        EXPECT_EQ(a.output(0), b.output(0));
      }
    }
}

}  // namespace
}  // namespace gnp::fuzzy

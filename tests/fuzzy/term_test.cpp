#include "fuzzy/term.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace gnp::fuzzy {
namespace {

TEST(Term, EveryKindHasAnFllNameThatParsesBack) {
  EXPECT_EQ(all_term_kinds().size(), 20u);
  for (const term_kind k : all_term_kinds())
    EXPECT_EQ(parse_term_kind(to_string(k)), k);
  EXPECT_FALSE(parse_term_kind("Triangel"));
}

TEST(Term, TriangleUsesTheToleranceAndTheHeight) {
  const term t("t", term_kind::triangle, {0.0, 1.0, 3.0, 0.5});
  EXPECT_EQ(t.height(), 0.5);
  EXPECT_EQ(t.parameters().size(), 3u);
  EXPECT_DOUBLE_EQ(t.membership(0.5), 0.25);
  EXPECT_DOUBLE_EQ(t.membership(2.0), 0.25);
  EXPECT_EQ(t.membership(1.0 + 1e-7), 0.5);  // within 1e-6 of the peak
  // Within the tolerance of a vertex, fuzzylite still interpolates: slightly below 0.
  EXPECT_DOUBLE_EQ(t.membership(-1e-7), -5e-8);
  EXPECT_EQ(t.membership(3.5), 0.0);
  EXPECT_TRUE(std::isnan(t.membership(std::nan(""))));
  EXPECT_EQ(t.fll_parameters(), (std::vector<double>{0.0, 1.0, 3.0, 0.5}));
}

TEST(Term, ShapesAgreeWithTheirFormulas) {
  EXPECT_DOUBLE_EQ(term("g", term_kind::gaussian, {1.0, 2.0}).membership(3.0), std::exp(-0.5));
  EXPECT_DOUBLE_EQ(term("b", term_kind::bell, {0.0, 2.0, 1.0}).membership(2.0), 0.5);
  EXPECT_DOUBLE_EQ(term("s", term_kind::sigmoid, {0.0, 3.0}).membership(0.0), 0.5);
  EXPECT_DOUBLE_EQ(term("r", term_kind::ramp, {2.0, 0.0}).membership(0.5), 0.75);
  EXPECT_EQ(term("r", term_kind::rectangle, {1.0, 2.0}).membership(2.0000001), 1.0);
  EXPECT_DOUBLE_EQ(term("z", term_kind::z_shape, {0.0, 2.0}).membership(1.0), 0.5);
  EXPECT_DOUBLE_EQ(term("s", term_kind::s_shape, {0.0, 2.0}).membership(0.5), 0.125);
  EXPECT_DOUBLE_EQ(term("c", term_kind::cosine, {0.0, 2.0}).membership(0.5), 0.5);
  EXPECT_DOUBLE_EQ(term("k", term_kind::spike, {0.0, 10.0}).membership(1.0), std::exp(-1.0));
  EXPECT_DOUBLE_EQ(term("c", term_kind::concave, {0.0, 1.0}).membership(0.5), 1.0 / 1.5);
  EXPECT_EQ(term("p", term_kind::pi_shape, {0.0, 1.0, 2.0, 3.0}).membership(1.5), 1.0);
  EXPECT_EQ(term("k", term_kind::constant, {4.5}).membership(100.0), 4.5);
}

TEST(Term, DiscreteInterpolatesBetweenPairsAndClampsOutside) {
  const term d("d", term_kind::discrete, {0.0, 0.0, 1.0, 1.0, 3.0, 0.0});
  EXPECT_EQ(d.membership(-5.0), 0.0);
  EXPECT_DOUBLE_EQ(d.membership(0.25), 0.25);
  EXPECT_EQ(d.membership(1.0), 1.0);
  EXPECT_DOUBLE_EQ(d.membership(2.0), 0.5);
  EXPECT_EQ(d.membership(7.0), 0.0);
  const term h("h", term_kind::discrete, {0.0, 1.0, 1.0, 1.0, 0.5});
  EXPECT_EQ(h.height(), 0.5);
  EXPECT_EQ(h.membership(0.5), 0.5);
  EXPECT_THROW(term("x", term_kind::discrete, {1.0, 0.0, 0.0, 1.0}), std::invalid_argument);
}

TEST(Term, LinearIsADotProductWithAnOptionalConstant) {
  const double inputs[2] = {2.0, -1.0};
  EXPECT_EQ(term("l", term_kind::linear, {3.0, 4.0}).membership(0.0, inputs), 2.0);
  EXPECT_EQ(term("l", term_kind::linear, {3.0, 4.0, 10.0}).membership(0.0, inputs), 12.0);
  EXPECT_EQ(term("l", term_kind::linear, {3.0}).membership(0.0, inputs), 6.0);
  EXPECT_TRUE(term("l", term_kind::linear, {}).depends_on_inputs());
}

TEST(Term, FunctionIsItsFormulaOverXAndTheVariables) {
  const std::vector<std::string> inputs{"a"}, outputs{"y"};
  const term f("f", formula("x * a + y", inputs, outputs));
  EXPECT_EQ(f.kind(), term_kind::function);
  EXPECT_TRUE(f.depends_on_inputs());
  ASSERT_NE(f.function_formula(), nullptr);
  EXPECT_EQ(f.function_formula()->text(), "x * a + y");
  EXPECT_TRUE(f.fll_parameters().empty());
  const double in[1] = {2.0}, out[1] = {0.5};
  EXPECT_EQ(f.membership(3.0, in, out), 6.5);
  // Not a shape: NaN goes into the formula (and comes out of it here).
  EXPECT_TRUE(std::isnan(f.membership(std::nan(""), in, out)));
  EXPECT_EQ(f.tsukamoto(0.25, 0.0, 1.0, in, out), 1.0);
  EXPECT_EQ(f, term("f", formula("x * a + y", inputs, outputs)));
  EXPECT_FALSE(f == term("f", formula("x*a + y", inputs, outputs)));
  EXPECT_EQ(term("l", term_kind::linear, {}).function_formula(), nullptr);
  EXPECT_THROW(term("f", term_kind::function, {1.0}), std::invalid_argument);
}

TEST(Term, TsukamotoInvertsMonotonicTerms) {
  const term ramp("r", term_kind::ramp, {0.0, 10.0});
  EXPECT_DOUBLE_EQ(ramp.tsukamoto(0.3, 0.0, 10.0), 3.0);
  const term sig("s", term_kind::sigmoid, {5.0, 2.0});
  EXPECT_NEAR(sig.membership(sig.tsukamoto(0.7, 0.0, 10.0)), 0.7, 1e-12);
  EXPECT_EQ(sig.tsukamoto(1.0, 0.0, 10.0), 10.0);
  const term s("s", term_kind::s_shape, {0.0, 4.0});
  EXPECT_NEAR(s.membership(s.tsukamoto(0.2, 0.0, 4.0)), 0.2, 1e-12);
  // Non-monotonic terms return their membership of the degree, as fuzzylite does.
  const term tri("t", term_kind::triangle, {0.0, 1.0, 2.0});
  EXPECT_EQ(tri.tsukamoto(0.5, 0.0, 2.0), tri.membership(0.5));
}

TEST(Term, WrongParameterCountsAreRefused) {
  EXPECT_THROW(term("t", term_kind::triangle, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(term("t", term_kind::trapezoid, {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}),
               std::invalid_argument);
  EXPECT_THROW(term("c", term_kind::constant, {1.0, 2.0}), std::invalid_argument);
}

TEST(Tolerance, ComparisonsMatchFuzzylite) {
  EXPECT_TRUE(is_eq(1.0, 1.0 + 5e-7));
  EXPECT_FALSE(is_lt(1.0, 1.0 + 5e-7));
  EXPECT_TRUE(is_lt(1.0, 1.0 + 2e-6));
  EXPECT_TRUE(is_le(1.0 + 5e-7, 1.0));
  EXPECT_FALSE(is_gt(1.0 + 5e-7, 1.0));
  const double nan = std::nan(""), inf = INFINITY;
  EXPECT_TRUE(is_eq(nan, nan));
  EXPECT_TRUE(is_le(nan, nan));
  EXPECT_FALSE(is_le(nan, 1.0));
  EXPECT_FALSE(is_ge(1.0, nan));
  EXPECT_FALSE(is_lt(nan, 1.0));
  EXPECT_TRUE(is_le(inf, inf));
  EXPECT_FALSE(is_lt(inf, inf));
  EXPECT_TRUE(is_lt(-inf, inf));
  EXPECT_TRUE(is_ge(inf, 3.0));
}

}  // namespace
}  // namespace gnp::fuzzy

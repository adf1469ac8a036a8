#pragma once
// Membership functions (terms) of linguistic variables, with the semantics of fuzzylite 6.
//
// A term is a small value type: a name, a kind and its parameters in FLL order, plus an optional
// height that scales the membership (default 1). The kinds and their FLL parameters are
//
//   Triangle a b c            Trapezoid a b c d        Rectangle start end
//   Ramp start end            Gaussian mean sd         GaussianProduct meanA sdA meanB sdB
//   Bell center width slope   Sigmoid inflection slope SigmoidDifference left rising falling right
//   SigmoidProduct left rising falling right           SShape start end    ZShape start end
//   PiShape bottomLeft topLeft topRight bottomRight    Spike center width
//   Concave inflection end    Cosine center width      Discrete x1 y1 x2 y2 ... (sorted by x)
//   Constant value            Linear c1 ... cN [c0]    (Takagi-Sugeno consequents)
//   Function FORMULA          (fuzzy/formula.hpp; inputs and outputs, Takagi-Sugeno too)
//
// Every kind but Constant and Linear accepts one extra trailing parameter, the height. Vertices
// are compared with fuzzylite's tolerance of 1e-6 (Triangle, Trapezoid, ...). Membership of NaN
// is NaN. Constant and Linear ignore x; Linear is c1*v1 + ... + cN*vN (+ c0 when there is one
// more coefficient than inputs), where v are the current input values of the engine. Function
// is its formula at x with the engine's current input and output values (an output's value is
// the one it has when the membership is asked for: from this call once it is defuzzified, else
// from the previous call), and takes no height.

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/formula.hpp"

namespace gnp::fuzzy {

// fuzzylite's "no value" and unbounded range ends, which FLL files and the engines use freely.
inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();
inline constexpr double inf = std::numeric_limits<double>::infinity();

/// `x` limited to [lo, hi] as a locked range does it; NaN (no value) stays NaN.
inline double clip(double x, double lo, double hi) {
  if (x > hi) return hi;
  if (x < lo) return lo;
  return x;
}

enum class term_kind {
  triangle,
  trapezoid,
  rectangle,
  ramp,
  gaussian,
  gaussian_product,
  bell,
  sigmoid,
  sigmoid_difference,
  sigmoid_product,
  s_shape,
  z_shape,
  pi_shape,
  spike,
  concave,
  cosine,
  discrete,
  constant,
  linear,
  function,
};

/// The FLL class name of a kind ("Triangle", "SigmoidProduct", ...).
std::string_view to_string(term_kind kind) noexcept;
/// The kind named by an FLL class name, or nothing for an unknown name.
std::optional<term_kind> parse_term_kind(std::string_view fll_name) noexcept;
/// Every kind, in declaration order (for listings and tests).
std::span<const term_kind> all_term_kinds() noexcept;

/// fuzzylite's comparisons with the tolerance 1e-6 (`fl::fuzzylite::macheps()`): two values
/// closer than the tolerance, or both NaN, are equal.
inline constexpr double tolerance = 1e-6;
// Equivalent to fuzzylite's `a == b || |a - b| < tol || (both NaN)` and its companions, written
// with one subtraction: a - b is exactly -(b - a), and every comparison with NaN is false.
inline bool is_eq(double a, double b) noexcept {
  return a == b || std::abs(a - b) < tolerance || (a != a && b != b);
}
inline bool is_lt(double a, double b) noexcept {
  return (b - a) >= tolerance;
}
inline bool is_gt(double a, double b) noexcept {
  return (a - b) >= tolerance;
}
inline bool is_le(double a, double b) noexcept {
  const double d = a - b;
  return d < tolerance || (d != d && (a == b || (a != a && b != b)));
}
inline bool is_ge(double a, double b) noexcept {
  const double d = b - a;
  return d < tolerance || (d != d && (a == b || (a != a && b != b)));
}

class term {
 public:
  term() = default;

  /// A term of `kind` with `parameters` in FLL order (height last, if given). Throws
  /// `std::invalid_argument` with a message saying how many parameters were expected when the
  /// count is wrong (the FLL and JSON readers turn it into an `input_error` with a location).
  term(std::string name, term_kind kind, std::vector<double> parameters);
  /// A Function term.
  term(std::string name, fuzzy::formula f);

  const std::string& name() const noexcept { return m_name; }
  void set_name(std::string name) { m_name = std::move(name); }
  term_kind kind() const noexcept { return m_kind; }
  /// The shape parameters, without the height.
  const std::vector<double>& parameters() const noexcept { return m_parameters; }
  double height() const noexcept { return m_height; }
  /// Parameters as written in FLL: the shape parameters, then the height when it is not 1.
  std::vector<double> fll_parameters() const;

  /// The formula of a Function term, else null.
  const fuzzy::formula* function_formula() const noexcept {
    return m_formula ? &*m_formula : nullptr;
  }

  /// True for Linear and Function, whose values depend on the engine's variables (and so cannot
  /// be sampled once when compiling).
  bool depends_on_inputs() const noexcept {
    return m_kind == term_kind::linear || m_kind == term_kind::function;
  }

  /// The membership degree of x. `inputs` and `outputs` are the engine's current variable
  /// values, used only by Linear (inputs) and Function (both).
  double membership(double x, std::span<const double> inputs = {},
                    std::span<const double> outputs = {}) const noexcept;

  /// fuzzylite's `Term::tsukamoto`: the value z whose membership is `degree`, for the monotonic
  /// kinds (Ramp, Sigmoid, SShape, ZShape, Concave); every other kind returns membership(degree).
  double tsukamoto(double degree, double minimum, double maximum,
                   std::span<const double> inputs = {},
                   std::span<const double> outputs = {}) const noexcept;

  friend bool operator==(const term&, const term&) = default;

 private:
  std::string m_name;
  term_kind m_kind = term_kind::constant;
  std::vector<double> m_parameters{0.0};
  double m_height = 1.0;
  std::optional<fuzzy::formula> m_formula;  ///< Function only
};

}  // namespace gnp::fuzzy

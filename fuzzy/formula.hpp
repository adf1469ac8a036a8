#pragma once
// The formula of fuzzylite 6's Function term, `term: NAME Function FORMULA`, evaluated with
// muParser.
//
// A formula reads `x` (the value the membership is asked for) and the current values of the
// system's variables by name. fuzzylite's syntax is kept: its tokens are split as fuzzylite
// splits them (around `( ) , ! ~ ^ * / % + -`, then at spaces), each token is checked against
// fuzzylite's vocabulary and handed to muParser, which parses and evaluates. What is accepted:
//
//   operators, tightest first   ~ (negation) and ! (1 when the operand is not 1, else 0);
//                               ^ (right to left); * / %; + -; and; or
//   functions                   abs acos acosh asin asinh atan atan2 atanh ceil cos cosh eq exp
//                               fabs floor fmod ge gt le log log10 log1p lt max min neq pow round
//                               sin sinh sqrt tan tanh (max, min, pow, atan2, fmod and the
//                               comparisons take two arguments)
//   operands                    numbers (`2`, `.5`, `1.`, `1e3`), nan, inf, x, variable names
//
// with fuzzylite's meanings: comparisons, `and`, `or` and `!` use its tolerance of 1e-6 and give
// 1 or 0 (`a and b` is 1 when both are 1), min and max ignore a NaN operand, round is half away
// from zero. As in fuzzylite there is no unary minus (`-x` is refused; write `~x`), and a name
// that is neither a function, a number nor a known variable is refused ("unknown variable").
// Not supported, though fuzzylite accepts them: a function without parentheses (`sin x`) and
// unary operators in a row other than `~~` (`!~x`).
//
// Evaluation is thread-safe and deterministic: the parsed formula is immutable and shared by the
// copies of a term; each thread evaluates with its own muParser instance bound to its own
// variable values, made on the thread's first evaluation of that formula.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace gnp::fuzzy {

/// A variable a formula reads: `x`, or an input or output variable of the system by index.
struct formula_variable {
  enum class source { x, input, output };
  std::string name;
  source from = source::x;
  std::size_t index = 0;
  friend bool operator==(const formula_variable&, const formula_variable&) = default;
};

class formula {
 public:
  /// Parses `text` over `x` and the variables named in `inputs` and `outputs` (the indices of the
  /// result are positions in these lists). Throws `std::invalid_argument` saying what is wrong,
  /// e.g. "unknown variable 'zz'" or "muParser: Missing parenthesis".
  formula(std::string text, std::span<const std::string> inputs,
          std::span<const std::string> outputs);

  const std::string& text() const noexcept;
  /// The variables the formula reads, each once, in order of first appearance.
  std::span<const formula_variable> variables() const noexcept;

  /// The formula at x with the engine's current input and output values (a variable beyond the
  /// given values reads NaN). NaN if muParser fails, which a parsed formula does not do.
  double evaluate(double x, std::span<const double> inputs,
                  std::span<const double> outputs) const noexcept;

  friend bool operator==(const formula& a, const formula& b) {
    return a.text() == b.text() && std::equal(a.variables().begin(), a.variables().end(),
                                              b.variables().begin(), b.variables().end());
  }

  struct parsed;

 private:
  std::shared_ptr<const parsed> m_parsed;
};

}  // namespace gnp::fuzzy

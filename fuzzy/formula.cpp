#include "fuzzy/formula.hpp"

#include <muParser.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "fuzzy/number_text.hpp"
#include "fuzzy/term.hpp"

namespace gnp::fuzzy {

struct formula::parsed {
  std::string text;
  std::string expression;  ///< the muParser text: variables renamed v0, v1, ...
  std::vector<formula_variable> variables;
};

namespace {

using unary = double (*)(double);
using binary = double (*)(double, double);

double truth(bool b) {
  return b ? 1.0 : 0.0;
}
double negate(double a) {
  return -a;
}
double logical_not(double a) {
  return truth(!is_eq(a, 1.0));
}
double logical_and(double a, double b) {
  return truth(is_eq(a, 1.0) && is_eq(b, 1.0));
}
double logical_or(double a, double b) {
  return truth(is_eq(a, 1.0) || is_eq(b, 1.0));
}
double modulo(double a, double b) {
  return std::fmod(a, b);
}
double max_ignoring_nan(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return a > b ? a : b;
}
double min_ignoring_nan(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return a < b ? a : b;
}

struct unary_function {
  const char* name;
  unary f;
};
struct binary_function {
  const char* name;
  binary f;
};

// fuzzylite 6's FunctionFactory, function for function.
const auto unary_functions = std::to_array<unary_function>({
    {"abs", [](double a) { return std::fabs(a); }},
    {"acos", [](double a) { return std::acos(a); }},
    {"acosh", [](double a) { return std::acosh(a); }},
    {"asin", [](double a) { return std::asin(a); }},
    {"asinh", [](double a) { return std::asinh(a); }},
    {"atan", [](double a) { return std::atan(a); }},
    {"atanh", [](double a) { return std::atanh(a); }},
    {"ceil", [](double a) { return std::ceil(a); }},
    {"cos", [](double a) { return std::cos(a); }},
    {"cosh", [](double a) { return std::cosh(a); }},
    {"exp", [](double a) { return std::exp(a); }},
    {"fabs", [](double a) { return std::fabs(a); }},
    {"floor", [](double a) { return std::floor(a); }},
    {"log", [](double a) { return std::log(a); }},
    {"log10", [](double a) { return std::log10(a); }},
    {"log1p", [](double a) { return std::log1p(a); }},
    {"round", [](double a) { return std::round(a); }},
    {"sin", [](double a) { return std::sin(a); }},
    {"sinh", [](double a) { return std::sinh(a); }},
    {"sqrt", [](double a) { return std::sqrt(a); }},
    {"tan", [](double a) { return std::tan(a); }},
    {"tanh", [](double a) { return std::tanh(a); }},
});
const auto binary_functions = std::to_array<binary_function>({
    {"atan2", [](double a, double b) { return std::atan2(a, b); }},
    {"eq", [](double a, double b) { return truth(is_eq(a, b)); }},
    {"fmod", modulo},
    {"ge", [](double a, double b) { return truth(is_ge(a, b)); }},
    {"gt", [](double a, double b) { return truth(is_gt(a, b)); }},
    {"le", [](double a, double b) { return truth(is_le(a, b)); }},
    {"lt", [](double a, double b) { return truth(is_lt(a, b)); }},
    {"max", max_ignoring_nan},
    {"min", min_ignoring_nan},
    {"neq", [](double a, double b) { return truth(!is_eq(a, b)); }},
    {"pow", [](double a, double b) { return std::pow(a, b); }},
});

bool is_function(std::string_view token) {
  for (const auto& f : unary_functions)
    if (token == f.name) return true;
  for (const auto& f : binary_functions)
    if (token == f.name) return true;
  return false;
}

bool is_operator(std::string_view token) {
  static constexpr std::array<std::string_view, 10> ops{"!", "~", "^", "*",   "/",
                                                        "%", "+", "-", "and", "or"};
  for (const auto op : ops)
    if (token == op) return true;
  return false;
}

// fuzzylite's Function::space followed by its whitespace tokenizer.
std::vector<std::string> tokens(std::string_view text) {
  std::string spaced;
  for (const char c : text) {
    if (std::string_view("(),!~^*/%+-").find(c) != std::string_view::npos) {
      spaced += ' ';
      spaced += c;
      spaced += ' ';
    } else {
      spaced += c;
    }
  }
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < spaced.size()) {
    while (i < spaced.size() && std::isspace(static_cast<unsigned char>(spaced[i])))
      ++i;
    std::size_t j = i;
    while (j < spaced.size() && !std::isspace(static_cast<unsigned char>(spaced[j])))
      ++j;
    if (j > i) out.push_back(spaced.substr(i, j - i));
    i = j;
  }
  return out;
}

// A number as fuzzylite's operand reader takes it (a stream read of the whole token: `2`, `.5`,
// `1.`, `1e3`); signs never reach here, the tokenizer splits them off.
bool is_number(std::string_view t) {
  auto digit = [&](std::size_t i) {
    return i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]));
  };
  std::size_t i = 0, digits = 0;
  for (; digit(i); ++i)
    ++digits;
  if (i < t.size() && t[i] == '.')
    for (++i; digit(i); ++i)
      ++digits;
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    const std::size_t exponent = ++i;
    for (; digit(i); ++i) {
    }
    if (i == exponent) return false;
  }
  return i == t.size();
}

void configure(mu::Parser& p) {
  p.EnableOptimizer(false);  // evaluate in the formula's order, as fuzzylite's tree does
  p.DefineNameChars("0123456789_abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ");
  p.DefineOprtChars("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ+-*^/%");
  p.DefineInfixOprtChars("~!");
  p.ClearFun();
  p.ClearConst();
  p.ClearInfixOprt();
  p.ClearPostfixOprt();
  p.ClearOprt();
  for (const auto& f : unary_functions)
    p.DefineFun(f.name, f.f);
  for (const auto& f : binary_functions)
    p.DefineFun(f.name, f.f);
  // fuzzylite's unary operators bind tighter than its power: ~2^2 is 4.
  p.DefineInfixOprt("~", negate, mu::prPOW + 1);
  p.DefineInfixOprt("!", logical_not, mu::prPOW + 1);
  p.DefineOprt("%", modulo, mu::prMUL_DIV);
  p.DefineOprt("and", logical_and, mu::prLAND);
  p.DefineOprt("or", logical_or, mu::prLOR);
  p.DefineConst("nan", nan);
  p.DefineConst("inf", inf);
}

// muParser reports positions in the translated text, which the reader never sees.
std::string without_position(std::string m) {
  for (const std::string_view marker :
       {" at expression position ", " at position ", " (position: "}) {
    const auto at = m.find(marker);
    if (at == std::string::npos) continue;
    auto end = at + marker.size();
    while (end < m.size() && std::isdigit(static_cast<unsigned char>(m[end])))
      ++end;
    if (end < m.size() && m[end] == ')') ++end;
    m.erase(at, end - at);
  }
  while (!m.empty() && (m.back() == '.' || m.back() == ' '))
    m.pop_back();
  return m;
}

// The muParser name of a formula's k-th variable. (Appending, not `"v" + ...`, which GCC 12
// misreports as an overlapping copy.)
std::string alias(std::size_t k) {
  std::string out(1, 'v');
  out += std::to_string(k);
  return out;
}

// One thread's muParser for one formula, with the storage its variables are bound to.
struct bound_parser {
  std::weak_ptr<const formula::parsed> owner;
  mu::Parser parser;
  std::vector<double> values;
};

bound_parser& parser_for(const std::shared_ptr<const formula::parsed>& f) {
  // Keyed by address and checked against the owner, so that a formula freed and another made at
  // the same address never share a parser.
  thread_local std::unordered_map<const formula::parsed*, std::unique_ptr<bound_parser>> cache;
  auto it = cache.find(f.get());
  if (it != cache.end() && !it->second->owner.expired()) return *it->second;
  if (it != cache.end()) cache.erase(it);
  for (auto i = cache.begin(); i != cache.end();)
    i = i->second->owner.expired() ? cache.erase(i) : std::next(i);
  auto b = std::make_unique<bound_parser>();
  b->owner = f;
  b->values.assign(f->variables.size(), nan);
  configure(b->parser);
  for (std::size_t k = 0; k < b->values.size(); ++k)
    b->parser.DefineVar(alias(k), &b->values[k]);
  b->parser.SetExpr(f->expression);
  return *cache.emplace(f.get(), std::move(b)).first->second;
}

}  // namespace

formula::formula(std::string text, std::span<const std::string> inputs,
                 std::span<const std::string> outputs) {
  auto p = std::make_shared<parsed>();
  p->text = std::move(text);
  const std::vector<std::string> words = tokens(p->text);
  if (words.empty()) throw std::invalid_argument("empty formula");
  auto variable = [&](const std::string& name) {
    for (std::size_t k = 0; k < p->variables.size(); ++k)
      if (p->variables[k].name == name) return k;
    formula_variable v{name, formula_variable::source::x, 0};
    bool found = name == "x";  // x wins over a variable called x, as in fuzzylite
    for (std::size_t i = 0; !found && i < inputs.size(); ++i)
      if (inputs[i] == name) {
        v.from = formula_variable::source::input;
        v.index = i;
        found = true;
      }
    for (std::size_t i = 0; !found && i < outputs.size(); ++i)
      if (outputs[i] == name) {
        v.from = formula_variable::source::output;
        v.index = i;
        found = true;
      }
    if (!found) throw std::invalid_argument("unknown variable '" + name + "'");
    p->variables.push_back(std::move(v));
    return p->variables.size() - 1;
  };
  std::string& e = p->expression;
  for (std::size_t k = 0; k < words.size(); ++k) {
    const std::string& w = words[k];
    // muParser takes a function only when its '(' follows it directly.
    if (!e.empty() && !(w == "(" && k > 0 && is_function(words[k - 1]))) e += ' ';
    if (w == "(" || w == ")" || w == "," || is_operator(w)) {
      // A double negation is the identity; muParser takes one prefix operator at a time.
      if (w == "~" && k + 1 < words.size() && words[k + 1] == "~") {
        ++k;
        continue;
      }
      e += w;
    } else if (is_function(w)) {
      if (k + 1 >= words.size() || words[k + 1] != "(")
        throw std::invalid_argument("expected '(' after the function '" + w + "'");
      e += w;
    } else if (w == "nan" || w == "inf") {
      e += w;
    } else if (is_number(w)) {
      e += format_number(std::strtod(w.c_str(), nullptr));
    } else {
      e += alias(variable(w));
    }
  }
  // Parse now, so that a bad formula is refused when the system is read.
  try {
    mu::Parser check;
    configure(check);
    std::vector<double> values(p->variables.size(), 0.0);
    for (std::size_t k = 0; k < values.size(); ++k)
      check.DefineVar(alias(k), &values[k]);
    check.SetExpr(e);
    check.Eval();
    if (check.GetNumResults() != 1)
      throw std::invalid_argument("',' outside the arguments of a function");
  } catch (const mu::Parser::exception_type& error) {
    throw std::invalid_argument("muParser: " + without_position(error.GetMsg()));
  }
  m_parsed = std::move(p);
}

// A moved-from formula has nothing parsed: it reads as empty and evaluates to NaN.
const std::string& formula::text() const noexcept {
  static const std::string none;
  return m_parsed ? m_parsed->text : none;
}

std::span<const formula_variable> formula::variables() const noexcept {
  if (!m_parsed) return {};
  return m_parsed->variables;
}

double formula::evaluate(double x, std::span<const double> inputs,
                         std::span<const double> outputs) const noexcept {
  if (!m_parsed) return nan;
  try {
    bound_parser& b = parser_for(m_parsed);
    for (std::size_t k = 0; k < b.values.size(); ++k) {
      const formula_variable& v = m_parsed->variables[k];
      switch (v.from) {
        case formula_variable::source::x:
          b.values[k] = x;
          break;
        case formula_variable::source::input:
          b.values[k] = v.index < inputs.size() ? inputs[v.index] : nan;
          break;
        case formula_variable::source::output:
          b.values[k] = v.index < outputs.size() ? outputs[v.index] : nan;
          break;
      }
    }
    return b.parser.Eval();
  } catch (...) {
    return nan;
  }
}

}  // namespace gnp::fuzzy

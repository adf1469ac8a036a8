#include "fuzzy/term.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace gnp::fuzzy {

namespace {

struct kind_info {
  term_kind kind;
  std::string_view name;
  int required;  ///< -1: any count (Discrete pairs, Linear)
};

constexpr std::array<kind_info, 20> kinds{{
    {term_kind::triangle, "Triangle", 3},
    {term_kind::trapezoid, "Trapezoid", 4},
    {term_kind::rectangle, "Rectangle", 2},
    {term_kind::ramp, "Ramp", 2},
    {term_kind::gaussian, "Gaussian", 2},
    {term_kind::gaussian_product, "GaussianProduct", 4},
    {term_kind::bell, "Bell", 3},
    {term_kind::sigmoid, "Sigmoid", 2},
    {term_kind::sigmoid_difference, "SigmoidDifference", 4},
    {term_kind::sigmoid_product, "SigmoidProduct", 4},
    {term_kind::s_shape, "SShape", 2},
    {term_kind::z_shape, "ZShape", 2},
    {term_kind::pi_shape, "PiShape", 4},
    {term_kind::spike, "Spike", 2},
    {term_kind::concave, "Concave", 2},
    {term_kind::cosine, "Cosine", 2},
    {term_kind::discrete, "Discrete", -1},
    {term_kind::constant, "Constant", 1},
    {term_kind::linear, "Linear", -1},
    {term_kind::function, "Function", -1},
}};

constexpr std::array<term_kind, 20> kind_list = [] {
  std::array<term_kind, 20> out{};
  for (std::size_t i = 0; i < kinds.size(); ++i)
    out[i] = kinds[i].kind;
  return out;
}();

double op_min(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return a < b ? a : b;
}

const kind_info& info(term_kind k) {
  return kinds[static_cast<std::size_t>(k)];
}

double discrete_membership(const std::vector<double>& xy, double x) {
  // xy holds x0 y0 x1 y1 ... sorted by x, at least one pair.
  const std::size_t n = xy.size() / 2;
  if (is_le(x, xy[0])) return xy[1];
  if (is_ge(x, xy[2 * (n - 1)])) return xy[2 * (n - 1) + 1];
  // First pair with x_i >= x (std::lower_bound on the x's).
  std::size_t lo = 0;
  std::size_t count = n;
  while (count > 0) {
    const std::size_t step = count / 2;
    if (xy[2 * (lo + step)] < x) {
      lo += step + 1;
      count -= step + 1;
    } else {
      count = step;
    }
  }
  if (is_eq(x, xy[2 * lo])) return xy[2 * lo + 1];
  // First pair with x_i > x (std::upper_bound).
  std::size_t hi = 0;
  count = n;
  while (count > 0) {
    const std::size_t step = count / 2;
    if (!(x < xy[2 * (hi + step)])) {
      hi += step + 1;
      count -= step + 1;
    } else {
      count = step;
    }
  }
  const std::size_t below = lo - 1;
  const double x0 = xy[2 * below], y0 = xy[2 * below + 1];
  const double x1 = xy[2 * hi], y1 = xy[2 * hi + 1];
  return (y1 - y0) / (x1 - x0) * (x - x0) + y0;
}

}  // namespace

std::string_view to_string(term_kind kind) noexcept {
  return info(kind).name;
}

std::optional<term_kind> parse_term_kind(std::string_view fll_name) noexcept {
  for (const auto& k : kinds)
    if (k.name == fll_name) return k.kind;
  return std::nullopt;
}

std::span<const term_kind> all_term_kinds() noexcept {
  return kind_list;
}

term::term(std::string name, term_kind kind, std::vector<double> parameters)
    : m_name(std::move(name)), m_kind(kind), m_parameters(std::move(parameters)) {
  const kind_info& k = info(kind);
  const std::size_t n = m_parameters.size();
  if (kind == term_kind::linear) return;
  if (kind == term_kind::function)
    throw std::invalid_argument("Function takes a formula, not numbers");
  if (kind == term_kind::discrete) {
    if (n < 2)
      throw std::invalid_argument("Discrete needs at least one pair 'x y', got " +
                                  std::to_string(n) + " parameters");
    if (n % 2 == 1) {
      m_height = m_parameters.back();
      m_parameters.pop_back();
    }
    // fuzzylite keeps the pairs as given; membership assumes they are sorted by x.
    for (std::size_t i = 2; i < m_parameters.size(); i += 2)
      if (m_parameters[i] < m_parameters[i - 2])
        throw std::invalid_argument("Discrete pairs must be sorted by x, got " +
                                    std::to_string(m_parameters[i]) + " after " +
                                    std::to_string(m_parameters[i - 2]));
    return;
  }
  const std::size_t required = static_cast<std::size_t>(k.required);
  const bool takes_height = kind != term_kind::constant;
  if (n == required + 1 && takes_height) {
    m_height = m_parameters.back();
    m_parameters.pop_back();
  } else if (n != required) {
    throw std::invalid_argument(
        std::string(k.name) + " needs " + std::to_string(required) +
        (takes_height ? " parameters (and an optional height)" : " parameter") + ", got " +
        std::to_string(n));
  }
}

term::term(std::string name, fuzzy::formula f)
    : m_name(std::move(name)),
      m_kind(term_kind::function),
      m_parameters{},
      m_formula(std::move(f)) {}

std::vector<double> term::fll_parameters() const {
  std::vector<double> out = m_parameters;
  if (m_kind != term_kind::constant && m_kind != term_kind::linear &&
      m_kind != term_kind::function && !is_eq(m_height, 1.0))
    out.push_back(m_height);
  return out;
}

double term::membership(double x, std::span<const double> inputs,
                        std::span<const double> outputs) const noexcept {
  const auto& p = m_parameters;
  const double h = m_height;
  switch (m_kind) {
    case term_kind::constant:
      return p[0];
    case term_kind::linear: {
      double result = 0.0;
      const std::size_t n = std::min(inputs.size(), p.size());
      for (std::size_t i = 0; i < n; ++i)
        result += p[i] * inputs[i];
      if (p.size() > inputs.size()) result += p.back();
      return result;
    }
    case term_kind::function:
      return m_formula->evaluate(x, inputs, outputs);
    default:
      break;
  }
  if (std::isnan(x)) return nan;
  switch (m_kind) {
    case term_kind::triangle: {
      const double a = p[0], b = p[1], c = p[2];
      if (is_lt(x, a) || is_gt(x, c)) return h * 0.0;
      if (is_eq(x, b)) return h * 1.0;
      if (is_lt(x, b)) {
        if (a == -inf) return h * 1.0;
        return h * (x - a) / (b - a);
      }
      if (c == inf) return h * 1.0;
      return h * (c - x) / (c - b);
    }
    case term_kind::trapezoid: {
      const double a = p[0], b = p[1], c = p[2], d = p[3];
      if (is_lt(x, a) || is_gt(x, d)) return h * 0.0;
      if (is_lt(x, b)) {
        if (a == -inf) return h * 1.0;
        return h * op_min(1.0, (x - a) / (b - a));
      }
      if (is_le(x, c)) return h * 1.0;
      if (is_lt(x, d)) {
        if (d == inf) return h * 1.0;
        return h * (d - x) / (d - c);
      }
      if (d == inf) return h * 1.0;
      return h * 0.0;
    }
    case term_kind::rectangle:
      return (is_ge(x, p[0]) && is_le(x, p[1])) ? h * 1.0 : h * 0.0;
    case term_kind::ramp: {
      const double s = p[0], e = p[1];
      if (is_eq(s, e)) return h * 0.0;
      if (is_lt(s, e)) {
        if (is_le(x, s)) return h * 0.0;
        if (is_ge(x, e)) return h * 1.0;
        return h * (x - s) / (e - s);
      }
      if (is_ge(x, s)) return h * 0.0;
      if (is_le(x, e)) return h * 1.0;
      return h * (s - x) / (s - e);
    }
    case term_kind::gaussian:
      return h * std::exp((-(x - p[0]) * (x - p[0])) / (2.0 * p[1] * p[1]));
    case term_kind::gaussian_product: {
      double a = 1.0, b = 1.0;
      if (is_lt(x, p[0])) a = std::exp((-(x - p[0]) * (x - p[0])) / (2.0 * p[1] * p[1]));
      if (is_gt(x, p[2])) b = std::exp((-(x - p[2]) * (x - p[2])) / (2.0 * p[3] * p[3]));
      return h * a * b;
    }
    case term_kind::bell:
      return h * (1.0 / (1.0 + std::pow(std::abs((x - p[0]) / p[1]), 2.0 * p[2])));
    case term_kind::sigmoid:
      return h * 1.0 / (1.0 + std::exp(-p[1] * (x - p[0])));
    case term_kind::sigmoid_difference: {
      const double a = 1.0 / (1.0 + std::exp(-p[1] * (x - p[0])));
      const double b = 1.0 / (1.0 + std::exp(-p[2] * (x - p[3])));
      return h * std::abs(a - b);
    }
    case term_kind::sigmoid_product: {
      const double a = 1.0 + std::exp(-p[1] * (x - p[0]));
      const double b = 1.0 + std::exp(-p[2] * (x - p[3]));
      return h * 1.0 / (a * b);
    }
    case term_kind::s_shape: {
      const double s = p[0], e = p[1];
      if (is_le(x, s)) return h * 0.0;
      if (is_le(x, 0.5 * (s + e))) return h * (2.0 * std::pow((x - s) / (e - s), 2));
      if (is_lt(x, e)) return h * (1.0 - 2.0 * std::pow((x - e) / (e - s), 2));
      return h * 1.0;
    }
    case term_kind::z_shape: {
      const double s = p[0], e = p[1];
      if (is_le(x, s)) return h * 1.0;
      if (is_le(x, 0.5 * (s + e))) return h * (1.0 - 2.0 * std::pow((x - s) / (e - s), 2));
      if (is_lt(x, e)) return h * (2.0 * std::pow((x - e) / (e - s), 2));
      return h * 0.0;
    }
    case term_kind::pi_shape: {
      const double bl = p[0], tl = p[1], tr = p[2], br = p[3];
      double s;
      if (is_le(x, bl))
        s = 0.0;
      else if (is_le(x, 0.5 * (bl + tl)))
        s = 2.0 * std::pow((x - bl) / (tl - bl), 2);
      else if (is_lt(x, tl))
        s = 1.0 - 2.0 * std::pow((x - tl) / (tl - bl), 2);
      else
        s = 1.0;
      double z;
      if (is_le(x, tr))
        z = 1.0;
      else if (is_le(x, 0.5 * (tr + br)))
        z = 1.0 - 2.0 * std::pow((x - tr) / (br - tr), 2);
      else if (is_lt(x, br))
        z = 2.0 * std::pow((x - br) / (br - tr), 2);
      else
        z = 0.0;
      return h * s * z;
    }
    case term_kind::spike:
      return h * std::exp(-std::abs(10.0 / p[1] * (x - p[0])));
    case term_kind::concave: {
      const double i = p[0], e = p[1];
      if (is_le(i, e)) {
        if (is_lt(x, e)) return h * (e - i) / (2.0 * e - i - x);
      } else {
        if (is_gt(x, e)) return h * (i - e) / (i - 2.0 * e + x);
      }
      return h * 1.0;
    }
    case term_kind::cosine: {
      const double c = p[0], w = p[1];
      if (is_lt(x, c - 0.5 * w) || is_gt(x, c + 0.5 * w)) return h * 0.0;
      const double pi = 4.0 * std::atan(1.0);
      return h * (0.5 * (1.0 + std::cos(2.0 / w * pi * (x - c))));
    }
    case term_kind::discrete:
      return h * discrete_membership(p, x);
    case term_kind::constant:
    case term_kind::linear:
    case term_kind::function:
      break;
  }
  return nan;
}

double term::tsukamoto(double w, double minimum, double maximum, std::span<const double> inputs,
                       std::span<const double> outputs) const noexcept {
  const auto& p = m_parameters;
  switch (m_kind) {
    case term_kind::ramp:
      return (p[1] - p[0]) / (1.0 - 0.0) * (w - 0.0) + p[0];
    case term_kind::sigmoid: {
      if (is_eq(w, 1.0)) return is_ge(p[1], 0.0) ? maximum : minimum;
      if (is_eq(w, 0.0)) return is_ge(p[1], 0.0) ? minimum : maximum;
      return p[0] + (std::log(1.0 / w - 1.0) / -p[1]);
    }
    case term_kind::s_shape: {
      const double diff = p[1] - p[0];
      const double a = p[0] + std::sqrt(0.5 * w * diff * diff);
      const double b = p[1] + std::sqrt(-0.5 * (w - 1.0) * diff * diff);
      return std::abs(w - membership(a)) < std::abs(w - membership(b)) ? a : b;
    }
    case term_kind::z_shape: {
      const double diff = p[1] - p[0];
      const double a = p[0] + std::sqrt(-0.5 * (w - 1.0) * diff * diff);
      const double b = p[1] + std::sqrt(0.5 * w * diff * diff);
      return std::abs(w - membership(a)) < std::abs(w - membership(b)) ? a : b;
    }
    case term_kind::concave:
      return (p[0] - p[1]) / membership(w) + 2 * p[1] - p[0];
    default:
      return membership(w, inputs, outputs);
  }
}

}  // namespace gnp::fuzzy

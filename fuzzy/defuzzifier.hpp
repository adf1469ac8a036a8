#pragma once
// Defuzzifiers of fuzzylite 6.
//
// Integral defuzzifiers sample the aggregated membership mu of an output at `resolution`
// midpoints x_i = min + (i + 0.5) (max - min) / resolution, i = 0..resolution-1:
//   Centroid            sum(mu x) / sum(mu)
//   Bisector            walks in from both ends, adding to the lighter side, and returns the
//                       area-weighted point where the halves meet (fuzzylite's algorithm)
//   MeanOfMaximum       mean of the first and last samples of the first plateau of the maximum
//   SmallestOfMaximum   first sample of the maximum
//   LargestOfMaximum    last sample of the maximum
// They return NaN when min + max is not finite. Weighted defuzzifiers read the activated terms
// (degree w, term z) directly: WeightedAverage sum(w z) / sum(w), WeightedSum sum(w z), where
// z is the term's value (Takagi-Sugeno) or its inverse `tsukamoto(w)`.

#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string_view>

#include "fuzzy/term.hpp"

namespace gnp::fuzzy {

enum class defuzzifier_kind {
  centroid,
  bisector,
  mean_of_maximum,
  smallest_of_maximum,
  largest_of_maximum,
  weighted_average,
  weighted_sum,
};

/// How a weighted defuzzifier computes z; fuzzylite's Automatic behaves like Tsukamoto for every
/// term (Constant and Linear return their value either way).
enum class weighted_type { automatic, takagi_sugeno, tsukamoto };

std::string_view to_string(defuzzifier_kind k) noexcept;
std::string_view to_string(weighted_type t) noexcept;
std::optional<defuzzifier_kind> parse_defuzzifier_kind(std::string_view fll_name) noexcept;
std::optional<weighted_type> parse_weighted_type(std::string_view fll_name) noexcept;
std::span<const defuzzifier_kind> all_defuzzifier_kinds() noexcept;

struct defuzzifier {
  defuzzifier_kind kind = defuzzifier_kind::centroid;
  int resolution = 100;                           ///< samples, integral kinds only; >= 1
  weighted_type type = weighted_type::automatic;  ///< weighted kinds only

  bool integral() const noexcept {
    return kind != defuzzifier_kind::weighted_average && kind != defuzzifier_kind::weighted_sum;
  }
  friend bool operator==(const defuzzifier&, const defuzzifier&) = default;
};

/// Integral defuzzification of `mu` (a callable double -> double) over [minimum, maximum], exactly
/// as fuzzylite computes it (same sample points, same order of operations).
template <class Membership>
double defuzzify_integral(const defuzzifier& d, Membership&& mu, double minimum, double maximum);

// ---- implementation ----

template <class Membership>
double defuzzify_integral(const defuzzifier& d, Membership&& mu, double minimum, double maximum) {
  if (!std::isfinite(minimum + maximum)) return std::numeric_limits<double>::quiet_NaN();
  const int n = d.resolution;
  const double dx = (maximum - minimum) / n;
  switch (d.kind) {
    case defuzzifier_kind::centroid: {
      double area = 0.0;
      double xcentroid = 0.0;
      for (int i = 0; i < n; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = mu(x);
        xcentroid += y * x;
        area += y;
      }
      return xcentroid / area;
    }
    case defuzzifier_kind::bisector: {
      int counter = n;
      int left = 0;
      int right = 0;
      double left_area = 0.0;
      double right_area = 0.0;
      double x_left = minimum;
      double x_right = maximum;
      while (counter-- > 0) {
        if (is_le(left_area, right_area)) {
          x_left = minimum + (left + 0.5) * dx;
          left_area += mu(x_left);
          ++left;
        } else {
          x_right = maximum - (right + 0.5) * dx;
          right_area += mu(x_right);
          ++right;
        }
      }
      return (left_area * x_right + right_area * x_left) / (left_area + right_area);
    }
    case defuzzifier_kind::mean_of_maximum: {
      double ymax = -1.0;
      double xsmallest = minimum;
      double xlargest = maximum;
      bool same_plateau = false;
      for (int i = 0; i < n; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = mu(x);
        if (is_gt(y, ymax)) {
          ymax = y;
          xsmallest = x;
          xlargest = x;
          same_plateau = true;
        } else if (same_plateau && is_eq(y, ymax)) {
          xlargest = x;
        } else if (is_lt(y, ymax)) {
          same_plateau = false;
        }
      }
      return 0.5 * (xlargest + xsmallest);
    }
    case defuzzifier_kind::smallest_of_maximum: {
      double ymax = -1.0;
      double xsmallest = minimum;
      for (int i = 0; i < n; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = mu(x);
        if (is_gt(y, ymax)) {
          xsmallest = x;
          ymax = y;
        }
      }
      return xsmallest;
    }
    case defuzzifier_kind::largest_of_maximum: {
      double ymax = -1.0;
      double xlargest = maximum;
      for (int i = 0; i < n; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = mu(x);
        if (is_ge(y, ymax)) {
          ymax = y;
          xlargest = x;
        }
      }
      return xlargest;
    }
    case defuzzifier_kind::weighted_average:
    case defuzzifier_kind::weighted_sum:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace gnp::fuzzy

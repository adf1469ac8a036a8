#include <array>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/hedge.hpp"
#include "fuzzy/norm.hpp"

namespace gnp::fuzzy {

namespace {

template <class E, std::size_t N>
struct name_table {
  std::array<std::pair<E, std::string_view>, N> entries;
  std::array<E, N> values;

  constexpr explicit name_table(std::array<std::pair<E, std::string_view>, N> e)
      : entries(e), values{} {
    for (std::size_t i = 0; i < N; ++i)
      values[i] = e[i].first;
  }
  std::string_view name(E v) const noexcept {
    for (const auto& [k, n] : entries)
      if (k == v) return n;
    return {};
  }
  std::optional<E> parse(std::string_view n) const noexcept {
    for (const auto& [k, s] : entries)
      if (s == n) return k;
    return std::nullopt;
  }
};

constexpr name_table<t_norm, 7> t_norms({{
    {t_norm::minimum, "Minimum"},
    {t_norm::algebraic_product, "AlgebraicProduct"},
    {t_norm::bounded_difference, "BoundedDifference"},
    {t_norm::drastic_product, "DrasticProduct"},
    {t_norm::einstein_product, "EinsteinProduct"},
    {t_norm::hamacher_product, "HamacherProduct"},
    {t_norm::nilpotent_minimum, "NilpotentMinimum"},
}});

constexpr name_table<s_norm, 9> s_norms({{
    {s_norm::maximum, "Maximum"},
    {s_norm::algebraic_sum, "AlgebraicSum"},
    {s_norm::bounded_sum, "BoundedSum"},
    {s_norm::drastic_sum, "DrasticSum"},
    {s_norm::einstein_sum, "EinsteinSum"},
    {s_norm::hamacher_sum, "HamacherSum"},
    {s_norm::nilpotent_maximum, "NilpotentMaximum"},
    {s_norm::normalized_sum, "NormalizedSum"},
    {s_norm::unbounded_sum, "UnboundedSum"},
}});

constexpr name_table<hedge, 6> hedges({{
    {hedge::not_, "not"},
    {hedge::very, "very"},
    {hedge::somewhat, "somewhat"},
    {hedge::extremely, "extremely"},
    {hedge::seldom, "seldom"},
    {hedge::any, "any"},
}});

constexpr name_table<defuzzifier_kind, 7> defuzzifiers({{
    {defuzzifier_kind::centroid, "Centroid"},
    {defuzzifier_kind::bisector, "Bisector"},
    {defuzzifier_kind::mean_of_maximum, "MeanOfMaximum"},
    {defuzzifier_kind::smallest_of_maximum, "SmallestOfMaximum"},
    {defuzzifier_kind::largest_of_maximum, "LargestOfMaximum"},
    {defuzzifier_kind::weighted_average, "WeightedAverage"},
    {defuzzifier_kind::weighted_sum, "WeightedSum"},
}});

constexpr name_table<weighted_type, 3> weighted_types({{
    {weighted_type::automatic, "Automatic"},
    {weighted_type::takagi_sugeno, "TakagiSugeno"},
    {weighted_type::tsukamoto, "Tsukamoto"},
}});

}  // namespace

std::string_view to_string(t_norm n) noexcept {
  return t_norms.name(n);
}
std::string_view to_string(s_norm n) noexcept {
  return s_norms.name(n);
}
std::optional<t_norm> parse_t_norm(std::string_view n) noexcept {
  return t_norms.parse(n);
}
std::optional<s_norm> parse_s_norm(std::string_view n) noexcept {
  return s_norms.parse(n);
}
std::span<const t_norm> all_t_norms() noexcept {
  return t_norms.values;
}
std::span<const s_norm> all_s_norms() noexcept {
  return s_norms.values;
}

std::string_view to_string(hedge h) noexcept {
  return hedges.name(h);
}
std::optional<hedge> parse_hedge(std::string_view n) noexcept {
  return hedges.parse(n);
}
std::span<const hedge> all_hedges() noexcept {
  return hedges.values;
}

std::string_view to_string(defuzzifier_kind k) noexcept {
  return defuzzifiers.name(k);
}
std::string_view to_string(weighted_type t) noexcept {
  return weighted_types.name(t);
}
std::optional<defuzzifier_kind> parse_defuzzifier_kind(std::string_view n) noexcept {
  return defuzzifiers.parse(n);
}
std::optional<weighted_type> parse_weighted_type(std::string_view n) noexcept {
  return weighted_types.parse(n);
}
std::span<const defuzzifier_kind> all_defuzzifier_kinds() noexcept {
  return defuzzifiers.values;
}

}  // namespace gnp::fuzzy

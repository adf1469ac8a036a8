#pragma once
// An individual: a genome with its evaluation and its lineage.

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/genome.hpp"

namespace gnp {

template <Genome G>
struct individual {
  G genome{};
  /// Scalar fitness, higher is better; NaN until evaluated.
  double fitness = std::numeric_limits<double>::quiet_NaN();
  /// Named objectives of the problem (e.g. the raw function value, balls reached).
  std::vector<double> objectives;
  std::uint64_t id = 0;
  std::vector<std::uint64_t> parents;
  std::uint64_t birth_generation = 0;
  /// How many times this individual has been evaluated.
  std::uint64_t evaluations = 0;
  bool evaluated = false;
};

/// Fitness ordering used everywhere: NaN is worse than any number.
inline bool fitter(double a, double b) noexcept {
  if (std::isnan(a)) return false;
  if (std::isnan(b)) return true;
  return a > b;
}

namespace detail {
inline nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
inline double number_from(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}
}  // namespace detail

template <Genome G>
void to_json(nlohmann::json& j, const individual<G>& ind) {
  nlohmann::json objectives = nlohmann::json::array();
  for (const double o : ind.objectives)
    objectives.push_back(detail::number_or_null(o));
  j = {{"id", ind.id},
       {"parents", ind.parents},
       {"birth_generation", ind.birth_generation},
       {"evaluations", ind.evaluations},
       {"evaluated", ind.evaluated},
       {"fitness", detail::number_or_null(ind.fitness)},
       {"objectives", objectives},
       {"genome", ind.genome}};
}

template <Genome G>
void from_json(const nlohmann::json& j, individual<G>& ind) {
  const char* field = "id";
  try {
    ind.id = j.at("id").get<std::uint64_t>();
    field = "parents";
    ind.parents = j.at("parents").get<std::vector<std::uint64_t>>();
    field = "birth_generation";
    ind.birth_generation = j.at("birth_generation").get<std::uint64_t>();
    field = "evaluations";
    ind.evaluations = j.at("evaluations").get<std::uint64_t>();
    field = "evaluated";
    ind.evaluated = j.at("evaluated").get<bool>();
    field = "fitness";
    ind.fitness = detail::number_from(j.at("fitness"));
    field = "objectives";
    ind.objectives.clear();
    for (const auto& o : j.at("objectives"))
      ind.objectives.push_back(detail::number_from(o));
    field = "genome";
    ind.genome = j.at("genome").get<G>();
  } catch (const input_error& e) {
    throw e.nested(field);
  } catch (const nlohmann::json::exception& e) {
    throw input_error(field, e.what());
  }
}

}  // namespace gnp

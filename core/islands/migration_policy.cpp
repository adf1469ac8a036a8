#include "core/islands/migration_policy.hpp"

#include <numeric>

#include "core/individual.hpp"

namespace gnp {

migration_policy_registry_type& emigrant_selection_registry() {
  static migration_policy_registry_type r("island emigrant selection");
  return r;
}

migration_policy_registry_type& replacement_registry() {
  static migration_policy_registry_type r("island replacement");
  return r;
}

namespace {

std::vector<std::size_t> ranked(const std::vector<double>& fitness) {
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return fitter(fitness[a], fitness[b]); });
  return order;
}

// A partial Fisher-Yates shuffle: k distinct indices, each draw unbiased.
std::vector<std::size_t> random_distinct(std::size_t n, std::size_t k, rng& r) {
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t{0});
  for (std::size_t i = 0; i < k; ++i)
    std::swap(all[i], all[i + static_cast<std::size_t>(r.below(n - i))]);
  all.resize(k);
  return all;
}

[[maybe_unused]] const bool migration_policy_registered = [] {
  emigrant_selection_registry().add(
      {"best", "The k fittest emigrate (copies; they also stay home).", schema(),
       [](const nlohmann::json&) -> migration_policy {
         return [](const std::vector<double>& f, std::size_t k, rng&) {
           auto order = ranked(f);
           order.resize(k);
           return order;
         };
       }});
  emigrant_selection_registry().add(
      {"random", "k individuals drawn uniformly without replacement emigrate.", schema(),
       [](const nlohmann::json&) -> migration_policy {
         return [](const std::vector<double>& f, std::size_t k, rng& r) {
           return random_distinct(f.size(), k, r);
         };
       }});
  replacement_registry().add(
      {"worst", "Immigrants replace the k least fit, the best immigrant the worst native.",
       schema(), [](const nlohmann::json&) -> migration_policy {
         return [](const std::vector<double>& f, std::size_t k, rng&) {
           auto order = ranked(f);
           std::vector<std::size_t> out(order.rbegin(), order.rbegin() + static_cast<long>(k));
           return out;
         };
       }});
  replacement_registry().add({"random",
                              "Immigrants replace k natives drawn uniformly without replacement.",
                              schema(), [](const nlohmann::json&) -> migration_policy {
                                return [](const std::vector<double>& f, std::size_t k, rng& r) {
                                  return random_distinct(f.size(), k, r);
                                };
                              }});
  return true;
}();

}  // namespace
}  // namespace gnp

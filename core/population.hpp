#pragma once
// A population is an ordered vector of individuals; the order is part of the run's state (it is
// what every per-index random stream and every tie-break refers to).

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/individual.hpp"

namespace gnp {

template <Genome G>
using population = std::vector<individual<G>>;

/// Indices sorted from fittest to least fit; ties keep population order, so the ranking is a
/// deterministic function of the fitness values.
template <Genome G>
std::vector<std::size_t> ranking(const population<G>& pop) {
  std::vector<std::size_t> order(pop.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return fitter(pop[a].fitness, pop[b].fitness);
  });
  return order;
}

/// The first `k` indices of `ranking(pop)` into `out` (k at most the population's size), in
/// O(n log k) and without allocating once `out` has the capacity: what the elites need.
template <Genome G>
void fittest_first(const population<G>& pop, std::size_t k, std::vector<std::size_t>& out) {
  out.resize(pop.size());
  std::iota(out.begin(), out.end(), std::size_t{0});
  k = std::min(k, out.size());
  // Ties broken by index make the order total, so the partial sort gives the stable sort's head.
  std::partial_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(k), out.end(),
                    [&](std::size_t a, std::size_t b) {
                      if (fitter(pop[a].fitness, pop[b].fitness)) return true;
                      if (fitter(pop[b].fitness, pop[a].fitness)) return false;
                      return a < b;
                    });
  out.resize(k);
}

/// Index of the fittest individual (the first one among equals); the population must not be empty.
template <Genome G>
std::size_t best_index(const population<G>& pop) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < pop.size(); ++i)
    if (fitter(pop[i].fitness, pop[best].fitness)) best = i;
  return best;
}

}  // namespace gnp

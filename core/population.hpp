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

/// Index of the fittest individual (the first one among equals); the population must not be empty.
template <Genome G>
std::size_t best_index(const population<G>& pop) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < pop.size(); ++i)
    if (fitter(pop[i].fitness, pop[best].fitness)) best = i;
  return best;
}

}  // namespace gnp

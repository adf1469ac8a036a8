// pagmo2's sga on Rastrigin-10 with the GA settings of configs/rastrigin.json: population 100,
// SBX (probability 0.9, eta 15), polynomial mutation (eta 20, probability 1/dimension),
// tournament of 3. Prints one JSON object: generations, evaluations, seconds.
// Usage: pagmo_sga GENERATIONS SEED [COST]
// COST > 1 repeats the function COST times per evaluation, feeding each value back into the next
// as gnp's `rastrigin.cost_iterations` does, to emulate an expensive fitness.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <utility>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/rastrigin.hpp>

namespace {

// Rastrigin-10 repeated `cost` times, the computation of gnp's benchmark_function_problem.
struct costly_rastrigin {
  unsigned cost = 1;
  static double value(const std::vector<double>& x) {
    double sum = 10.0 * static_cast<double>(x.size());
    for (const double v : x)
      sum += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
    return sum;
  }
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    double f = value(x);
    std::vector<double> shifted = x;
    for (unsigned k = 1; k < cost; ++k) {
      shifted[0] = x[0] + f * 1e-300;
      f = value(shifted);
    }
    return {f};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(10, -5.12), pagmo::vector_double(10, 5.12)};
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: pagmo_sga GENERATIONS SEED [COST]\n");
    return 2;
  }
  const unsigned generations = static_cast<unsigned>(std::strtoul(argv[1], nullptr, 10));
  const unsigned seed = static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10));
  const unsigned cost = argc == 4 ? static_cast<unsigned>(std::strtoul(argv[3], nullptr, 10)) : 1;
  const pagmo::problem prob =
      cost > 1 ? pagmo::problem{costly_rastrigin{cost}} : pagmo::problem{pagmo::rastrigin{10}};
  pagmo::population pop{prob, 100, seed};
  const pagmo::algorithm algo{
      pagmo::sga(generations, 0.9, 15.0, 0.1, 20.0, 3u, "sbx", "polynomial", "tournament", seed)};
  const auto before = pop.get_problem().get_fevals();
  const auto t0 = std::chrono::steady_clock::now();
  pop = algo.evolve(pop);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto evaluations = pop.get_problem().get_fevals() - before;
  std::printf("{\"generations\": %u, \"evaluations\": %llu, \"seconds\": %.6f, \"best\": %.6g}\n",
              generations, static_cast<unsigned long long>(evaluations), seconds,
              pop.champion_f()[0]);
  return 0;
}

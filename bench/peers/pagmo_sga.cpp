// pagmo2's sga on Rastrigin-10 with the GA settings of configs/rastrigin.json: population 100,
// SBX (probability 0.9, eta 15), polynomial mutation (eta 20, probability 1/dimension),
// tournament of 3. Prints one JSON object: generations, evaluations, seconds.
// Usage: pagmo_sga GENERATIONS SEED

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/rastrigin.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: pagmo_sga GENERATIONS SEED\n");
    return 2;
  }
  const unsigned generations = static_cast<unsigned>(std::strtoul(argv[1], nullptr, 10));
  const unsigned seed = static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10));
  const pagmo::problem prob{pagmo::rastrigin{10}};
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

#pragma once
// Stage `select`: draws the parent pool for `vary` by tournament selection. Two parents per
// slot of the next population are drawn, enough for any make-up of elites, crossover and
// mutation offspring; `vary` consumes them in order.

#include "core/stage.hpp"

namespace gnp {

template <Genome G>
class tournament_select_stage final : public stage<G> {
 public:
  explicit tournament_select_stage(std::size_t size) : m_size(size) {}

  void run(engine_state<G>& s) override {
    rng r = rng::stream(s.seed, {s.generation, tag("select")});
    const std::size_t n = s.pop.size();
    s.parents.assign(2 * s.population_size, 0);
    for (auto& parent : s.parents) {
      std::size_t winner = static_cast<std::size_t>(r.below(n));
      for (std::size_t k = 1; k < m_size; ++k) {
        const auto challenger = static_cast<std::size_t>(r.below(n));
        if (fitter(s.pop[challenger].fitness, s.pop[winner].fitness)) winner = challenger;
      }
      parent = winner;
    }
  }

 private:
  std::size_t m_size;
};

}  // namespace gnp

#pragma once
// Stage `hill_climb`: local search on the best individuals after evaluation.
//
// Every `every` generations, for each of the `top_k` fittest individuals, `attempts` times:
// apply one neighbour move (a registered mutation that changes a single gene), evaluate the
// candidate on the same episodes as the generation (same generation, so the same shared
// streams), and keep it only if its fitness is strictly higher. All attempts of one individual
// run in sequence (each builds on the last accepted one); the individuals run in parallel.
// Every attempt counts towards the run's evaluations.

#include <memory>
#include <vector>

#include "core/operators.hpp"
#include "core/stage.hpp"

namespace gnp {

template <Genome G>
class hill_climb_stage final : public stage<G> {
 public:
  hill_climb_stage(std::size_t top_k, std::size_t attempts, std::size_t every,
                   std::unique_ptr<mutation<G>> move)
      : m_top_k(top_k), m_attempts(attempts), m_every(every), m_move(std::move(move)) {}

  void run(engine_state<G>& s) override {
    if (m_every == 0 || s.generation % m_every != 0) return;
    const auto order = ranking(s.pop);
    const std::size_t k = std::min(m_top_k, s.pop.size());
    std::vector<individual<G>> improved(k);
    s.executor->for_each(k, [&](std::size_t j) {
      const std::size_t slot = order[j];
      individual<G> current = s.pop[slot];
      for (std::size_t attempt = 0; attempt < m_attempts; ++attempt) {
        rng r = rng::stream(s.seed, {s.generation, slot, attempt, tag("hill_climb.move")});
        individual<G> candidate = current;
        m_move->apply(candidate.genome, r);
        const eval_context ctx{s.seed, s.generation, slot, tag("evaluate")};
        evaluation e = s.prob->evaluate(candidate.genome, ctx);
        ++candidate.evaluations;
        if (fitter(e.fitness, current.fitness)) {
          candidate.fitness = e.fitness;
          candidate.objectives = std::move(e.objectives);
          current = std::move(candidate);
        }
      }
      improved[j] = std::move(current);
    });
    for (std::size_t j = 0; j < k; ++j)
      s.pop[order[j]] = std::move(improved[j]);
    s.evaluations += k * m_attempts;
    for (const auto& ind : s.pop)
      s.offer_best(ind);
  }

 private:
  std::size_t m_top_k, m_attempts, m_every;
  std::unique_ptr<mutation<G>> m_move;
};

}  // namespace gnp

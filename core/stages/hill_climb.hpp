#pragma once
// Stage `hill-climb`: local search on the best individuals after evaluation.
//
// Every `every` generations, for each of the `top_k` fittest individuals, `attempts` times:
// apply one neighbour move (a registered mutation that changes a single gene), evaluate the
// candidate on the same episodes as the generation (same generation, so the same shared
// streams), and keep it only if its fitness is strictly higher. All attempts of one individual
// run in sequence (each builds on the last accepted one); the individuals run in parallel.
// Every attempt counts towards the run's evaluations.
//
// With `genes: "used"` a move changes only genes of the units the individual's latest
// evaluation executed (`evaluation::used`; for GNP the visited nodes): a graph that runs 3 of
// its 40 nodes is otherwise moved mostly where it never goes, and the candidate behaves exactly
// as its parent. An individual without a record of this generation (one the evaluate stage kept
// from an earlier generation) is moved anywhere.
//
// The stage tallies, over the run, `hill_climb.attempts`, `hill_climb.changed` (candidates
// whose fitness differs from that of the individual they were made from: the move changed the
// outcome of the episodes) and `hill_climb.accepted` in `engine_state::counters`.

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/operators.hpp"
#include "core/stage.hpp"

namespace gnp {

template <Genome G>
class hill_climb_stage final : public stage<G> {
 public:
  hill_climb_stage(std::size_t top_k, std::size_t attempts, std::size_t every,
                   std::unique_ptr<mutation<G>> move, bool used_genes)
      : m_top_k(top_k),
        m_attempts(attempts),
        m_every(every),
        m_move(std::move(move)),
        m_used_genes(used_genes) {}

  void run(engine_state<G>& s) override {
    if (m_every == 0 || s.generation % m_every != 0) return;
    const auto order = ranking(s.pop);
    const std::size_t k = std::min(m_top_k, s.pop.size());
    std::vector<individual<G>> improved(k);
    std::vector<std::uint64_t> changed(k, 0), accepted(k, 0);
    std::vector<std::vector<std::uint32_t>> improved_used(m_used_genes ? k : 0);
    static const std::vector<std::uint32_t> no_record;
    s.executor->for_each(k, [&](std::size_t j) {
      const std::size_t slot = order[j];
      individual<G> current = s.pop[slot];
      std::vector<std::uint32_t> current_used =
          m_used_genes && slot < s.used.size() ? s.used[slot] : no_record;
      for (std::size_t attempt = 0; attempt < m_attempts; ++attempt) {
        rng r = rng::stream(s.seed, {s.generation, slot, attempt, tag("hill_climb.move")});
        individual<G> candidate = current;
        if (m_used_genes)
          m_move->apply_within(candidate.genome, r, current_used);
        else
          m_move->apply(candidate.genome, r);
        const eval_context ctx{s.seed, s.generation, slot, tag("evaluate")};
        evaluation e = s.prob->evaluate(candidate.genome, ctx);
        ++candidate.evaluations;
        if (!same_bits(e.fitness, current.fitness)) ++changed[j];
        if (fitter(e.fitness, current.fitness)) {
          ++accepted[j];
          candidate.fitness = e.fitness;
          candidate.objectives = std::move(e.objectives);
          current = std::move(candidate);
          current_used = std::move(e.used);
        }
      }
      improved[j] = std::move(current);
      if (m_used_genes && slot < s.used.size()) improved_used[j] = std::move(current_used);
    });
    for (std::size_t j = 0; j < k; ++j) {
      s.pop[order[j]] = std::move(improved[j]);
      // The record names what the individual now in the slot executed.
      if (m_used_genes && order[j] < s.used.size()) s.used[order[j]] = std::move(improved_used[j]);
      s.counters["hill_climb.changed"] += changed[j];
      s.counters["hill_climb.accepted"] += accepted[j];
    }
    s.counters["hill_climb.attempts"] += k * m_attempts;
    s.evaluations += k * m_attempts;
    for (const auto& ind : s.pop)
      s.offer_best(ind);
  }

 private:
  // NaN against NaN is no change; 0.0 against -0.0 is.
  static bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
           (std::isnan(a) && std::isnan(b));
  }

  std::size_t m_top_k, m_attempts, m_every;
  std::unique_ptr<mutation<G>> m_move;
  bool m_used_genes;
};

}  // namespace gnp

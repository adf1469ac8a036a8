#pragma once
// Stage `vary`: builds the next population from the current one and the parent pool.
//
// Make-up: the `elites` fittest are copied unchanged (keeping their id and fitness), then
// `crossover_offspring` children of crossover (mutated too when `mutate_crossover_offspring`),
// then mutated copies of single parents for the rest. Each offspring draws from its own stream
// (seed, generation, offspring index), and ids are handed out in population order.

#include <memory>
#include <utility>

#include "core/operators.hpp"
#include "core/stage.hpp"

namespace gnp {

struct vary_makeup {
  std::size_t elites = 1;
  std::size_t crossover_offspring = 0;
  std::size_t mutation_offspring = 0;
  bool mutate_crossover_offspring = false;
};

template <Genome G>
class vary_stage final : public stage<G> {
 public:
  vary_stage(vary_makeup makeup, std::unique_ptr<crossover<G>> cx, std::unique_ptr<mutation<G>> mut)
      : m_makeup(makeup), m_crossover(std::move(cx)), m_mutation(std::move(mut)) {}

  void run(engine_state<G>& s) override {
    population<G> next;
    next.reserve(s.population_size);
    const auto order = ranking(s.pop);
    for (std::size_t e = 0; e < m_makeup.elites; ++e)
      next.push_back(s.pop[order[e]]);

    std::size_t cursor = 0;  // into the parent pool
    auto draw_parent = [&]() -> const individual<G>& {
      return s.pop[s.parents.at(cursor++ % s.parents.size())];
    };
    const std::uint64_t child_generation = s.generation + 1;
    auto make_child = [&](G genome, std::vector<std::uint64_t> parents) {
      individual<G> child;
      child.genome = std::move(genome);
      child.id = s.next_id++;
      child.parents = std::move(parents);
      child.birth_generation = child_generation;
      next.push_back(std::move(child));
    };

    const std::size_t cx_end = m_makeup.elites + m_makeup.crossover_offspring;
    while (next.size() < cx_end) {
      const std::size_t slot = next.size();
      rng r = rng::stream(s.seed, {s.generation, slot, tag("vary")});
      const auto& a = draw_parent();
      const auto& b = draw_parent();
      auto [c1, c2] = m_crossover->apply(a.genome, b.genome, r);
      if (m_makeup.mutate_crossover_offspring) {
        m_mutation->apply(c1, r);
        m_mutation->apply(c2, r);
      }
      make_child(std::move(c1), {a.id, b.id});
      if (next.size() < cx_end) make_child(std::move(c2), {a.id, b.id});
    }
    while (next.size() < s.population_size) {
      const std::size_t slot = next.size();
      rng r = rng::stream(s.seed, {s.generation, slot, tag("vary")});
      const auto& a = draw_parent();
      G g = a.genome;
      m_mutation->apply(g, r);
      make_child(std::move(g), {a.id});
    }
    s.pop = std::move(next);
    s.used.clear();  // the records were of the replaced population
  }

 private:
  vary_makeup m_makeup;
  std::unique_ptr<crossover<G>> m_crossover;
  std::unique_ptr<mutation<G>> m_mutation;
};

}  // namespace gnp

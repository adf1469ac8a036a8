#pragma once
// Stage `vary`: builds the next population from the current one and the parent pool.
//
// Make-up: the `elites` fittest are copied unchanged (keeping their id and fitness), then
// `crossover_offspring` children of crossover (mutated too when `mutate_crossover_offspring`),
// then mutated copies of single parents for the rest. Each offspring draws from its own stream
// (seed, generation, offspring index), and ids are handed out in population order.

#include <algorithm>
#include <limits>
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
    // The next population is built in the one replaced two generations ago: assigning into its
    // individuals reuses their genomes' and lists' memory, so a generation allocates nothing
    // per child once the first two have run.
    population<G>& next = m_next;
    next.resize(s.population_size);
    fittest_first(s.pop, m_makeup.elites, m_order);
    std::size_t slot = 0;
    for (; slot < m_makeup.elites; ++slot)
      next[slot] = s.pop[m_order[slot]];

    std::size_t cursor = 0;  // into the parent pool
    auto draw_parent = [&]() -> const individual<G>& {
      return s.pop[s.parents.at(cursor++ % s.parents.size())];
    };
    const std::uint64_t child_generation = s.generation + 1;
    // Everything but the genome as a default-constructed child has it.
    auto renew = [&](individual<G>& child, std::uint64_t a, const std::uint64_t* b) {
      child.fitness = std::numeric_limits<double>::quiet_NaN();
      child.objectives.clear();
      child.id = s.next_id++;
      child.parents.assign(1, a);
      if (b != nullptr) child.parents.push_back(*b);
      child.birth_generation = child_generation;
      child.evaluations = 0;
      child.evaluated = false;
    };

    const std::size_t cx_end =
        std::min(m_makeup.elites + m_makeup.crossover_offspring, s.population_size);
    while (slot < cx_end) {
      rng r = rng::stream(s.seed, {s.generation, slot, tag("vary")});
      const auto& a = draw_parent();
      const auto& b = draw_parent();
      const bool both = slot + 1 < cx_end;
      G& c1 = next[slot].genome;
      G& c2 = both ? next[slot + 1].genome : m_spare;
      m_crossover->apply_into(a.genome, b.genome, c1, c2, r);
      if (m_makeup.mutate_crossover_offspring) {
        m_mutation->apply(c1, r);
        m_mutation->apply(c2, r);
      }
      const std::uint64_t ids[2] = {a.id, b.id};
      renew(next[slot++], ids[0], &ids[1]);
      if (both) renew(next[slot++], ids[0], &ids[1]);
    }
    for (; slot < s.population_size; ++slot) {
      rng r = rng::stream(s.seed, {s.generation, slot, tag("vary")});
      const auto& a = draw_parent();
      next[slot].genome = a.genome;
      m_mutation->apply(next[slot].genome, r);
      renew(next[slot], a.id, nullptr);
    }
    std::swap(s.pop, next);
    // The records were of the replaced population; emptied, they keep their capacity.
    for (auto& u : s.used)
      u.clear();
  }

 private:
  vary_makeup m_makeup;
  std::unique_ptr<crossover<G>> m_crossover;
  std::unique_ptr<mutation<G>> m_mutation;
  population<G> m_next;              ///< the population replaced last generation, recycled
  std::vector<std::size_t> m_order;  ///< the elites' indices
  G m_spare{};                       ///< the unused second child of an odd crossover count
};

}  // namespace gnp

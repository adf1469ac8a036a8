#pragma once
// Variation operators of one genome type, registered by string id per genome type.
//
// Operators draw only from the generator they are handed; the engine derives it from
// (seed, generation, offspring index), so the offspring do not depend on thread scheduling.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/genome.hpp"
#include "core/registry.hpp"
#include "core/rng.hpp"

namespace gnp {

template <Genome G>
class crossover {
 public:
  virtual ~crossover() = default;
  /// Two children of parents `a` and `b`.
  virtual std::pair<G, G> apply(const G& a, const G& b, rng& r) const = 0;
  /// The same children, written over `c1` and `c2` (neither aliases a parent). The vary stage
  /// passes the genomes of a population it recycles, so an operator that assigns in place
  /// reuses their memory instead of allocating two genomes per pair.
  virtual void apply_into(const G& a, const G& b, G& c1, G& c2, rng& r) const {
    auto children = apply(a, b, r);
    c1 = std::move(children.first);
    c2 = std::move(children.second);
  }
};

template <Genome G>
class mutation {
 public:
  virtual ~mutation() = default;
  /// Changes `g` in place; may leave it unchanged (per-gene rates).
  virtual void apply(G& g, rng& r) const = 0;
  /// The same move confined to genes of the units in `used` (ascending, as in
  /// `evaluation::used`), so that it changes what the evaluated individual did. A move that
  /// knows no units, or an empty `used`, moves as `apply` does.
  virtual void apply_within(G& g, rng& r, const std::vector<std::uint32_t>& used) const {
    (void)used;
    apply(g, r);
  }
};

template <Genome G>
using crossover_registry_type =
    registry<std::unique_ptr<crossover<G>>, const typename G::space_type&>;
template <Genome G>
using mutation_registry_type =
    registry<std::unique_ptr<mutation<G>>, const typename G::space_type&>;

template <Genome G>
crossover_registry_type<G>& crossover_registry() {
  static crossover_registry_type<G> r(std::string("crossover (") + G::kind_name + ")");
  return r;
}

/// Mutations, and the single-gene neighbour moves hill-climbing uses, share this registry.
template <Genome G>
mutation_registry_type<G>& mutation_registry() {
  static mutation_registry_type<G> r(std::string("mutation (") + G::kind_name + ")");
  return r;
}

}  // namespace gnp

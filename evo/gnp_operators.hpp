#pragma once
// Variation operators of the GNP genome, registered for the `gnp` genome kind (see gnp list):
//
//   crossover  gnp_crossover      uniform node-wise crossover: each node (with all its sub-nodes,
//                                 Q-values included) is swapped between the two children with
//                                 probability `probability` (Pc, default 0.1)
//   mutation   gnp_mutation       per gene: each connection is redirected to a random node with
//                                 probability `connection_rate`, each sub-node's function is
//                                 replaced by another of the same node type with probability
//                                 `function_rate` (its Q-value reset to learner.initial_q, its
//                                 connections kept where the branch count allows and drawn anew
//                                 otherwise), and each used param gene moves by N(0, param_sd)
//                                 (clamped to [0, 1]) with probability `param_rate` (Pm, defaults
//                                 0.01)
//              connection_mutation  only the connection part (rate Pm)
//              function_mutation    only the function and param parts (rate Pm)
//   moves      single_connection  redirects one uniformly chosen connection to another node
//   (for the   single_function    gives one uniformly chosen sub-node another function of its
//   hill_climb                    type (Q reset); with one function of that type, moves its param
//   stage)     single_gene        one uniformly chosen gene of any kind (connection, function or
//                                 used param), changed as above
// Every operator draws only from the generator it is given.

#include <cstdint>
#include <utility>
#include <vector>

#include "core/operators.hpp"
#include "evo/gnp_space.hpp"

namespace gnp::evo {

class node_crossover final : public crossover<gnp_genome> {
 public:
  node_crossover(const gnp_space& space, double probability)
      : m_space(space), m_probability(probability) {}
  std::pair<gnp_genome, gnp_genome> apply(const gnp_genome& a, const gnp_genome& b,
                                          rng& r) const override;

 private:
  const gnp_space& m_space;
  double m_probability;
};

struct mutation_rates {
  double connection = 0.01;
  double function = 0.01;
  double param = 0.01;
  double param_sd = 0.1;
};

class gnp_mutation final : public mutation<gnp_genome> {
 public:
  gnp_mutation(const gnp_space& space, mutation_rates rates) : m_space(space), m_rates(rates) {}
  void apply(gnp_genome& g, rng& r) const override;

 private:
  const gnp_space& m_space;
  mutation_rates m_rates;
};

/// The hill-climbing neighbour moves: exactly one gene changes (when the genome has one that can).
class single_gene_move final : public mutation<gnp_genome> {
 public:
  /// structure: a connection or a function; any: also a param.
  enum class kind { connection, function, structure, any };
  single_gene_move(const gnp_space& space, kind k, double param_sd)
      : m_space(space), m_kind(k), m_param_sd(param_sd) {}
  void apply(gnp_genome& g, rng& r) const override;
  /// One gene of the nodes in `used` (the nodes an evaluation visited), chosen as `apply`
  /// chooses among all; indices outside the genome are ignored.
  void apply_within(gnp_genome& g, rng& r, const std::vector<std::uint32_t>& used) const override;

 private:
  void move(gnp_genome& g, rng& r, const std::vector<std::uint32_t>* nodes) const;

  const gnp_space& m_space;
  kind m_kind;
  double m_param_sd;
};

/// Gives sub-node `s` of node `i` the library entry `entry` (same type): Q reset to
/// learner.initial_q, connections kept up to the new branch count, new ones drawn from `r`.
void change_function(const gnp_space& space, gnp_genome& g, std::uint32_t i, std::size_t s,
                     std::uint32_t entry, rng& r);

}  // namespace gnp::evo

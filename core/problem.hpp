#pragma once
// A problem evaluates genomes of one type. Problems are plug-ins registered per genome type by
// string id (`problem_registry<G>()`), built from the config's `problem` block.
//
// `evaluate` is called concurrently from several threads on different genomes, so it must be
// safe to call concurrently on one problem object (const, no shared mutable state) and must take
// all its randomness from streams derived from the evaluation context. It may update learned
// state stored inside the genome (online-learned Q-values), which then is inherited.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/genome.hpp"
#include "core/registry.hpp"
#include "core/rng.hpp"

namespace gnp {

/// Where an evaluation happens: the inputs of every random stream it may derive.
struct eval_context {
  std::uint64_t seed = 0;        ///< the run seed
  std::uint64_t generation = 0;  ///< the generation being evaluated
  std::uint64_t slot = 0;        ///< the individual's index in the population (or attempt)
  std::uint64_t purpose = 0;     ///< a tag: tag("evaluate"), tag("hill-climb"), ...

  /// A stream private to this evaluation.
  rng stream(std::uint64_t extra = 0) const {
    return rng::stream(seed, {generation, slot, purpose, extra});
  }
  /// A stream shared by every evaluation of the generation (common random numbers, e.g. the
  /// episode starts every individual of a generation sees).
  rng shared_stream(std::uint64_t extra = 0) const {
    return rng::stream(seed, {generation, tag("shared"), extra});
  }
};

struct evaluation {
  double fitness = 0.0;  ///< higher is better
  std::vector<double> objectives;
  /// The genome units the evaluation executed, ascending (for `gnp`: the nodes it visited);
  /// empty when the problem does not say. Hill-climbing can confine its moves to them.
  std::vector<std::uint32_t> used;
};

template <Genome G>
class problem {
 public:
  virtual ~problem() = default;

  virtual evaluation evaluate(G& genome, const eval_context& ctx) const = 0;
  /// The same as `evaluate`, into `out`, every field of which it overwrites. The evaluate stage
  /// keeps one `out` per slot from one generation to the next, so a problem that writes its
  /// vectors in place (keeping their capacity) costs no allocation per individual.
  virtual void evaluate_into(G& genome, const eval_context& ctx, evaluation& out) const {
    out = evaluate(genome, ctx);
  }

  /// Names of the entries of `evaluation::objectives`, for reports.
  virtual std::vector<std::string> objective_names() const { return {}; }

  /// True when fitness depends on the generation (a new set of episodes each generation), so
  /// that elites are re-evaluated and fitness values of one generation stay comparable.
  virtual bool reevaluate_each_generation() const { return false; }

  /// Called once before the first generation of a new run (train node models, for example);
  /// what it returns is stored in every checkpoint and handed back by `restore` on resume.
  virtual nlohmann::json prepare(std::uint64_t /*seed*/) { return nullptr; }
  virtual void restore(const nlohmann::json& /*state*/) {}
};

template <Genome G>
using problem_registry_type = registry<std::unique_ptr<problem<G>>, const typename G::space_type&>;

template <Genome G>
problem_registry_type<G>& problem_registry() {
  static problem_registry_type<G> r(std::string("problem (") + G::kind_name + ")");
  return r;
}

}  // namespace gnp

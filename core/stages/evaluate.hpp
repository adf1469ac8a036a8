#pragma once
// Stage `evaluate`: evaluates, in parallel, every individual that has no fitness yet (or all of
// them when the problem's fitness depends on the generation, or with `all: true`). What each
// evaluation used (`evaluation::used`) is left in `engine_state::used` for the stages after it.

#include <string>
#include <vector>

#include "core/stage.hpp"

namespace gnp {

template <Genome G>
class evaluate_stage final : public stage<G> {
 public:
  explicit evaluate_stage(bool all) : m_all(all) {}

  void run(engine_state<G>& s) override {
    const bool all = m_all || s.prob->reevaluate_each_generation();
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < s.pop.size(); ++i)
      if (all || !s.pop[i].evaluated) todo.push_back(i);
    // Results go to a separate buffer first: a failure leaves the population untouched.
    std::vector<individual<G>> results(todo.size());
    // Records of this generation only; kept vectors keep their capacity, so a problem that
    // reports nothing costs no allocation here.
    s.used.resize(s.pop.size());
    for (auto& u : s.used)
      u.clear();
    try {
      s.executor->for_each(todo.size(), [&](std::size_t k) {
        individual<G> ind = s.pop[todo[k]];
        const eval_context ctx{s.seed, s.generation, todo[k], tag("evaluate")};
        evaluation e = s.prob->evaluate(ind.genome, ctx);
        ind.fitness = e.fitness;
        ind.objectives = std::move(e.objectives);
        ind.evaluated = true;
        ++ind.evaluations;
        results[k] = std::move(ind);
        s.used[todo[k]] = std::move(e.used);
      });
    } catch (const slot_failure& f) {
      const auto& ind = s.pop[todo[f.slot()]];
      throw std::runtime_error("problem '" + s.problem_id + "' failed on individual " +
                               std::to_string(todo[f.slot()]) + " (id " + std::to_string(ind.id) +
                               ") in generation " + std::to_string(s.generation) + ": " + f.what());
    }
    for (std::size_t k = 0; k < todo.size(); ++k)
      s.pop[todo[k]] = std::move(results[k]);
    s.evaluations += todo.size();
    // When fitness changes every generation, the best so far is the best of the latest
    // evaluation: an old lucky score on easier episodes must not stick.
    if (all) s.best.reset();
    for (const auto& ind : s.pop)
      s.offer_best(ind);
  }

 private:
  bool m_all;
};

}  // namespace gnp

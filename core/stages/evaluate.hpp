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
    m_todo.clear();
    for (std::size_t i = 0; i < s.pop.size(); ++i)
      if (all || !s.pop[i].evaluated) m_todo.push_back(i);
    // Results go to a separate buffer first: a failure leaves the population untouched. The
    // buffer and the evaluation records are swapped with the population's slots afterwards, so
    // from the second generation on they are assigned into memory that already has the
    // capacity: no allocation per individual for a problem that writes in place.
    if (m_results.size() < m_todo.size()) {
      m_results.resize(m_todo.size());
      m_evaluations.resize(m_todo.size());
    }
    // Records of this generation only (kept vectors keep their capacity).
    s.used.resize(s.pop.size());
    for (auto& u : s.used)
      u.clear();
    try {
      s.executor->for_each(m_todo.size(), [&](std::size_t k) {
        individual<G>& ind = m_results[k];
        ind = s.pop[m_todo[k]];
        evaluation& e = m_evaluations[k];
        const eval_context ctx{s.seed, s.generation, m_todo[k], tag("evaluate")};
        s.prob->evaluate_into(ind.genome, ctx, e);
        ind.fitness = e.fitness;
        ind.objectives = e.objectives;  // a copy: each side keeps its capacity
        ind.evaluated = true;
        ++ind.evaluations;
        s.used[m_todo[k]].swap(e.used);
      });
    } catch (const slot_failure& f) {
      const auto& ind = s.pop[m_todo[f.slot()]];
      throw std::runtime_error("problem '" + s.problem_id + "' failed on individual " +
                               std::to_string(m_todo[f.slot()]) + " (id " + std::to_string(ind.id) +
                               ") in generation " + std::to_string(s.generation) + ": " + f.what());
    }
    for (std::size_t k = 0; k < m_todo.size(); ++k)
      std::swap(s.pop[m_todo[k]], m_results[k]);
    s.evaluations += m_todo.size();
    // When fitness changes every generation, the best so far is the best of the latest
    // evaluation: an old lucky score on easier episodes must not stick.
    if (all) s.best.reset();
    for (const auto& ind : s.pop)
      s.offer_best(ind);
  }

 private:
  bool m_all;
  std::vector<std::size_t> m_todo;
  std::vector<individual<G>> m_results;
  std::vector<evaluation> m_evaluations;
};

}  // namespace gnp

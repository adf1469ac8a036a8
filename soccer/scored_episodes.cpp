#include "soccer/scored_episodes.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gnp::soccer {
namespace {

class scoring_observer final : public sim::step_observer {
 public:
  explicit scoring_observer(fitness::fitness_function& f) : m_f(f) {}
  void on_step(const sim::observation& before, const sim::command& cmd,
               const sim::observation& after) override {
    m_f.observe(before, cmd, after);
  }

 private:
  fitness::fitness_function& m_f;
};

}  // namespace

soccer_run run_scored_episodes(const episode_setting& setting, sim::controller& controller,
                               std::uint64_t episode_seed, std::size_t count) {
  sim::episode_runner runner(setting.world, setting.episode);
  const fitness::fitness_function_ptr fit = setting.fitness.clone();
  scoring_observer observer(*fit);
  sim::episode_hooks hooks;
  hooks.observer = &observer;
  hooks.reward = setting.reward;
  soccer_run out;
  out.episodes.reserve(count);
  out.scores.reserve(count);
  const std::size_t n_obj = fit->objective_names().size();
  std::vector<double> sums(n_obj, 0.0);
  std::vector<std::size_t> defined(n_obj, 0);
  double total = 0.0;
  for (std::size_t e = 0; e < count; ++e) {
    fit->begin();
    out.episodes.push_back(runner.run(setting.scenario, controller, episode_seed, e, hooks));
    fitness::episode_score s = fit->finish();
    if (!std::isfinite(s.score))
      throw std::runtime_error("fitness function returned a non-finite score");
    total += s.score;
    for (std::size_t k = 0; k < n_obj && k < s.objectives.size(); ++k)
      if (std::isfinite(s.objectives[k])) {
        sums[k] += s.objectives[k];
        ++defined[k];
      }
    out.scores.push_back(std::move(s));
  }
  out.result.fitness = count > 0 ? total / static_cast<double>(count) : 0.0;
  out.result.objectives.resize(n_obj);
  for (std::size_t k = 0; k < n_obj; ++k)
    out.result.objectives[k] = defined[k] > 0 ? sums[k] / static_cast<double>(defined[k])
                                              : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace gnp::soccer

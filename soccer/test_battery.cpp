#include "soccer/test_battery.hpp"

#include "core/error.hpp"
#include "core/individual.hpp"
#include "core/json_io.hpp"
#include "core/parallel.hpp"
#include "core/rng.hpp"
#include "sim/metrics.hpp"

namespace gnp::soccer {

std::uint64_t battery_episode_seed(std::uint64_t seed) noexcept {
  return derive_key(seed, {tag("soccer.test")});
}

std::size_t test_episodes(const sim::scenario& scenario, std::optional<std::size_t> requested,
                          std::size_t problem_episodes) {
  if (requested) return *requested;
  const std::size_t distinct = scenario.distinct_starts();
  return distinct > 0 ? distinct : problem_episodes;
}

std::unique_ptr<evo::gnp_program> test_program(const evo::gnp_space& space,
                                               const evo::gnp_genome& genome,
                                               const evo::rl_options& rl, bool online) {
  const evo::rl_options test_rl = online ? rl : rl.frozen();
  auto program = std::make_unique<evo::gnp_program>(space, genome, test_rl);
  program->set_stream_key(tag("soccer.test.program"));
  return program;
}

nlohmann::json test_scope::to_json() const {
  return {{"scenario", scenario},
          {"episodes", episodes},
          {"fitness", detail::number_or_null(fitness)},
          {"metrics", metrics}};
}

test_scope pooled_scope(const std::vector<const soccer_run*>& runs, const std::string& name) {
  std::vector<sim::episode_metrics> all;
  double score_sum = 0.0;
  for (const soccer_run* r : runs) {
    all.insert(all.end(), r->episodes.begin(), r->episodes.end());
    for (const auto& s : r->scores)
      score_sum += s.score;
  }
  const double n = static_cast<double>(all.size());
  return {name, all.size(), all.empty() ? 0.0 : score_sum / n, sim::summarize(all)};
}

test_battery::test_battery(const soccer_problem& scoring,
                           const std::vector<nlohmann::json>& scenarios,
                           std::optional<std::size_t> episodes, const std::string& where)
    : m_scoring(scoring) {
  if (scenarios.empty()) throw input_error(where, "must name at least one scenario");
  if (episodes && *episodes == 0) throw input_error("episodes", "must be >= 1");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string path = join_path(where, i);
    m_refs.push_back(sim::scenario_registry().resolve(scenarios[i], path));
    m_ids.push_back(m_refs.back().at("id").get<std::string>());
    m_scenarios.push_back(sim::scenario_registry().create(m_refs.back(), path, scoring.world()));
    m_episodes.push_back(test_episodes(*m_scenarios.back(), episodes, scoring.episodes()));
  }
}

std::vector<std::vector<soccer_run>> test_battery::run(
    const std::vector<const sim::controller*>& controllers, std::uint64_t seed, int threads) const {
  const std::size_t n_sc = m_scenarios.size();
  std::vector<std::vector<soccer_run>> out(controllers.size(), std::vector<soccer_run>(n_sc));
  const std::uint64_t episode_seed = battery_episode_seed(seed);
  parallel_executor executor(threads);
  executor.for_each(controllers.size() * n_sc, [&](std::size_t task) {
    const std::size_t c = task / n_sc;
    const std::size_t s = task % n_sc;
    const sim::controller_ptr controller = controllers[c]->clone();
    out[c][s] =
        m_scoring.run_episodes(*controller, episode_seed, m_episodes[s], m_scenarios[s].get());
  });
  return out;
}

std::vector<test_scope> test_battery::scopes(const std::vector<soccer_run>& runs) const {
  std::vector<test_scope> out;
  std::vector<const soccer_run*> all;
  for (std::size_t s = 0; s < runs.size() && s < m_ids.size(); ++s) {
    out.push_back(pooled_scope({&runs[s]}, m_ids[s]));
    all.push_back(&runs[s]);
  }
  out.push_back(pooled_scope(all, "all"));
  return out;
}

void test_battery::trace_first_episode(std::size_t s, const sim::controller& controller,
                                       std::uint64_t seed, sim::trace_writer& trace) const {
  sim::episode_runner runner(m_scoring.world(), m_scoring.episode());
  sim::episode_hooks hooks;
  hooks.trace = &trace;
  const sim::controller_ptr c = controller.clone();
  runner.run(*m_scenarios.at(s), *c, battery_episode_seed(seed), 0, hooks);
}

}  // namespace gnp::soccer

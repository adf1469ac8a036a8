#include "soccer/run_evaluation.hpp"

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "sim/metrics.hpp"
#include "soccer/run_directory.hpp"
#include "soccer/test_battery.hpp"

namespace gnp::soccer {

top_k_result evaluate_top_k(const std::filesystem::path& run_dir, const top_k_options& o) {
  const soccer_experiment x = load_run_experiment(run_dir);
  const run_population loaded = load_newest_population(x, run_dir);
  const test_battery battery(*x.soccer, {o.scenario}, o.episodes, "--scenario");
  top_k_result out;
  out.checkpoint = loaded.checkpoint;
  out.generation = loaded.generation;
  out.seed = o.seed.value_or(x.config.at("seed").get<std::uint64_t>());
  out.scenario = battery.scenario_ref(0);
  out.episodes = battery.episodes(0);
  out.objective_names = x.soccer->objective_names();
  const std::size_t k = std::min(o.k, loaded.pop.size());
  std::vector<std::unique_ptr<evo::gnp_program>> programs;
  std::vector<const sim::controller*> controllers;
  for (std::size_t r = 0; r < k; ++r) {
    programs.push_back(
        test_program(*x.space, loaded.pop[loaded.order[r]].genome, x.soccer->rl(), o.online));
    controllers.push_back(programs.back().get());
  }
  auto runs = battery.run(controllers, out.seed, o.threads);
  for (std::size_t r = 0; r < k; ++r) {
    const auto& ind = loaded.pop[loaded.order[r]];
    out.rows.push_back({r + 1, ind.id, ind.fitness, std::move(runs[r][0])});
  }
  return out;
}

nlohmann::json top_k_result::to_json() const {
  nlohmann::json rows_json = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json objectives = nlohmann::json::object();
    for (std::size_t k = 0; k < objective_names.size() && k < r.test.result.objectives.size(); ++k)
      objectives[objective_names[k]] = detail::number_or_null(r.test.result.objectives[k]);
    rows_json.push_back({{"rank", r.rank},
                         {"id", r.id},
                         {"training_fitness", detail::number_or_null(r.training_fitness)},
                         {"test_fitness", detail::number_or_null(r.test.result.fitness)},
                         {"objectives", objectives},
                         {"metrics", sim::summarize(r.test.episodes)}});
  }
  return {{"checkpoint", checkpoint.string()},
          {"generation", generation},
          {"seed", seed},
          {"scenario", scenario},
          {"episodes", episodes},
          {"objective_names", objective_names},
          {"rows", rows_json}};
}

}  // namespace gnp::soccer

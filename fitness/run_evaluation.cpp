#include "fitness/run_evaluation.hpp"

#include "control/model_cache.hpp"
#include "core/checkpoint.hpp"
#include "core/error.hpp"
#include "core/experiment.hpp"
#include "core/json_io.hpp"
#include "core/parallel.hpp"
#include "core/population.hpp"
#include "sim/metrics.hpp"

namespace gnp::fitness {

soccer_experiment load_soccer_experiment(const nlohmann::json& config, const std::string& where) {
  soccer_experiment x;
  try {
    x.config = resolve_config(config);
    if (x.config.at("genome").at("id") != "gnp")
      throw input_error("genome.id",
                        "not a gnp experiment: " + x.config.at("genome").at("id").dump());
    x.space = std::make_unique<evo::gnp_space>(x.config.at("genome").at("params"));
    x.owner =
        problem_registry<evo::gnp_genome>().create(x.config.at("problem"), "problem", *x.space);
    x.soccer = dynamic_cast<const soccer_problem*>(x.owner.get());
    if (x.soccer == nullptr)
      throw input_error("problem.id",
                        "not the soccer problem: " + x.config.at("problem").at("id").dump());
  } catch (const input_error& e) {
    throw e.nested(where);
  }
  return x;
}

soccer_experiment load_run_experiment(const std::filesystem::path& run_dir) {
  const auto file = run_dir / "config.json";
  if (!std::filesystem::exists(file))
    throw input_error(run_dir.string(), "not a run directory (no config.json)");
  // Trained node models come from the run's own cache, as when the run made them.
  control::set_model_cache_directory(run_dir / "models");
  return load_soccer_experiment(read_json_file(file), file.string());
}

run_population load_newest_population(const soccer_experiment& x,
                                      const std::filesystem::path& run_dir) {
  const std::string hash = config_identity_hash(x.config);
  run_population out;
  nlohmann::json doc;
  const auto candidates = list_checkpoints(run_dir / "checkpoints");
  for (auto it = candidates.rbegin(); it != candidates.rend() && doc.is_null(); ++it) {
    try {
      doc = read_checkpoint_document(it->second, hash);
      out.checkpoint = it->second;
    } catch (const corrupt_checkpoint&) {
      // An unreadable newest checkpoint: fall back to an older one, as resume does.
    }
  }
  if (doc.is_null()) throw input_error((run_dir / "checkpoints").string(), "no valid checkpoint");
  out.generation = doc.at("generation").get<std::uint64_t>();
  try {
    for (const auto& j : doc.at("population"))
      out.pop.push_back(j.get<individual<evo::gnp_genome>>());
  } catch (const input_error& e) {
    throw e.nested(out.checkpoint.string() + ": population");
  }
  out.order = ranking(out.pop);
  return out;
}

top_k_result evaluate_top_k(const std::filesystem::path& run_dir, const top_k_options& o) {
  soccer_experiment x = load_run_experiment(run_dir);
  top_k_result out;
  const run_population loaded = load_newest_population(x, run_dir);
  out.checkpoint = loaded.checkpoint;
  out.generation = loaded.generation;
  const auto& pop = loaded.pop;
  const auto world = x.soccer->world();
  out.scenario = sim::scenario_registry().resolve(o.scenario, "--scenario");
  const sim::scenario_ptr sc = sim::scenario_registry().create(out.scenario, "--scenario", world);
  out.episodes =
      o.episodes.value_or(sc->distinct_starts() > 0 ? sc->distinct_starts() : x.soccer->episodes());
  if (out.episodes == 0) throw input_error("--episodes", "must be >= 1");
  out.objective_names = x.soccer->objective_names();
  const auto& order = loaded.order;
  const std::size_t k = std::min(o.k, pop.size());
  out.rows.resize(k);
  const std::uint64_t seed = x.config.at("seed").get<std::uint64_t>();
  parallel_executor executor(o.threads);
  executor.for_each(k, [&](std::size_t r) {
    individual<evo::gnp_genome> ind = pop[order[r]];
    soccer_run_options ro;
    ro.scenario = sc.get();
    ro.episodes = out.episodes;
    if (!o.online) {
      ro.learning = false;
      ro.epsilon = 0.0;
    }
    const eval_context ctx{seed, out.generation, r, tag("eval.top_k")};
    top_k_row& row = out.rows[r];
    row.rank = r + 1;
    row.id = ind.id;
    row.training_fitness = ind.fitness;
    row.test = x.soccer->run(ind.genome, ctx, ro);
  });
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
          {"scenario", scenario},
          {"episodes", episodes},
          {"objective_names", objective_names},
          {"rows", rows_json}};
}

}  // namespace gnp::fitness

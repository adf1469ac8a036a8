// `gnp show INDIVIDUAL.json [--dot | --json]`: a GNP graph with its visit counts and unused
// nodes. The individual is a run's best.json (or a checkpoint's individual, or a bare genome);
// the run's config.json beside it (or --config) gives the node library and the problem, whose
// episodes are run in testing mode (no learning, greedy sub-nodes) to count visits.

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "control/model_store.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "evo/graph_export.hpp"
#include "soccer/run_directory.hpp"

namespace gnp::cli {
namespace {

struct show_options {
  std::string file;
  std::string config;
  std::string scenario;
  std::optional<long long> episodes;
  bool dot = false;
  bool json = false;
};

evo::gnp_genome genome_of(const nlohmann::json& doc, const std::string& where) {
  const nlohmann::json* g = &doc;
  std::string path;
  if (doc.contains("individual")) {
    g = &doc.at("individual");
    path = "individual";
  }
  if (g->contains("genome")) {
    g = &g->at("genome");
    path = join_path(path, "genome");
  }
  try {
    return g->get<evo::gnp_genome>();
  } catch (const input_error& e) {
    throw path.empty() ? e.in_file(where) : e.nested(where + ": " + path);
  }
}

int show(const show_options& o) {
  if (o.dot && o.json) throw input_error("--dot", "choose one of --dot and --json");
  const nlohmann::json doc = read_json_file(o.file);
  evo::gnp_genome g = genome_of(doc, o.file);
  std::filesystem::path config = o.config;
  if (config.empty()) {
    const auto beside = std::filesystem::path(o.file).parent_path() / "config.json";
    if (std::filesystem::exists(beside)) config = beside;
  }
  std::optional<evo::visit_counts> visits;
  nlohmann::json test;
  if (!config.empty()) {
    // Trained node models come from the run's directory beside its config, as in `gnp eval RUN`.
    control::model_store models(config.parent_path() / "models", &std::cerr);
    const soccer::soccer_experiment x =
        soccer::load_soccer_experiment(read_json_file(config), config.string(), models);
    try {
      x.space->validate(g);
    } catch (const input_error& e) {
      throw e.in_file(o.file);
    }
    soccer::soccer_run_options ro;
    ro.learning = false;
    ro.epsilon = 0.0;
    sim::scenario_ptr sc;
    if (!o.scenario.empty()) {
      sc = sim::scenario_registry().create(o.scenario, "--scenario", x.soccer->world());
      ro.scenario = sc.get();
    }
    if (o.episodes) {
      if (*o.episodes < 1) throw input_error("--episodes", "must be >= 1");
      ro.episodes = static_cast<std::size_t>(*o.episodes);
    }
    const std::uint64_t generation =
        doc.contains("generation") ? doc.at("generation").get<std::uint64_t>() : 0;
    const eval_context ctx{x.config.at("seed").get<std::uint64_t>(), generation, 0, tag("show")};
    const soccer::soccer_run run = x.soccer->run(g, ctx, ro);
    visits = evo::visit_counts{run.node_visits, run.sub_visits};
    nlohmann::json objectives = nlohmann::json::object();
    const auto names = x.soccer->objective_names();
    for (std::size_t k = 0; k < names.size() && k < run.result.objectives.size(); ++k)
      objectives[names[k]] = detail::number_or_null(run.result.objectives[k]);
    test = {{"fitness", run.result.fitness},
            {"episodes", run.episodes.size()},
            {"objectives", objectives},
            {"metrics", sim::summarize(run.episodes)},
            {"guard_trips", run.guard_trips}};
  }
  const evo::visit_counts* v = visits ? &*visits : nullptr;
  if (o.dot) {
    std::cout << evo::to_dot(g, v);
  } else if (o.json) {
    nlohmann::json out = evo::structure_json(g, v);
    if (!test.is_null()) out["test"] = test;
    std::cout << dump_pretty(out) << "\n";
  } else {
    const nlohmann::json s = evo::structure_json(g, v);
    const auto& c = s.at("counts");
    std::cout << "nodes " << c.at("nodes") << " (judgment " << c.at("judgment") << ", processing "
              << c.at("processing") << "), reachable " << c.at("reachable") << ", "
              << (v ? "visited " : "used ") << c.at("used") << "\n";
    std::cout << (v ? "never visited: " : "unreachable: ") << s.at("unused").dump() << "\n";
    if (!test.is_null())
      std::cout << "test fitness " << test.at("fitness") << " over " << test.at("episodes")
                << " episodes (no learning, greedy); " << test.at("objectives").dump() << "\n";
    std::cout << "use --dot for Graphviz or --json for the structure\n";
  }
  return exit_ok;
}

[[maybe_unused]] const bool show_registered = [] {
  add_command(
      {"show", "Show a GNP individual: graph (DOT), structure, visits, unused nodes", 50,
       [](CLI::App& app) -> action {
         auto o = std::make_shared<show_options>();
         app.add_option("individual", o->file, "best.json, an individual or a genome")->required();
         app.add_flag("--dot", o->dot, "write the graph as Graphviz DOT");
         app.add_flag("--json", o->json, "write the structure and unused nodes as JSON");
         app.add_option("--config", o->config,
                        "the run's config (default: config.json beside the file)");
         app.add_option("--scenario", o->scenario,
                        "scenario for the visit counts (default: the problem's)");
         app.add_option("--episodes", o->episodes,
                        "episodes for the visit counts (default: the problem's)");
         return [o] { return show(*o); };
       }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli

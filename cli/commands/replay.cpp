// `gnp replay TRACE.json [--out FILE.html]`
// `gnp replay --run RUN [--rank K] [--online] --scenario ID [--episodes N] [--steps N] [--seed S]
//             [--out FILE.html] [--trace FILE.json]`
// `gnp replay --controller ID | --model FILE [--online] --scenario ID [--episodes N] [--steps N]
//             [--seed S] [--world FILE] [--on-reach respawn|end] [--out FILE.html]
//             [--trace FILE.json]`
//
// Writes a self-contained HTML replay (replay/replay_page.hpp) of a JSON trace, or traces
// episodes first and replays them. With a run directory (or the `gnp-run` controller) the
// individual of rank K of the run's newest checkpoint drives, in testing mode, on the run's
// world and episode settings, and the page shows its graph with the node executing in each
// step. --controller and --scenario take an id or a JSON plug-in reference, as in `gnp sim`.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/command.hpp"
#include "cli/flag_values.hpp"
#include "control/model.hpp"
#include "core/error.hpp"
#include "evo/gnp_program.hpp"
#include "evo/graph_export.hpp"
#include "replay/replay_page.hpp"
#include "replay/trace_recording.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "sim/trace_reader.hpp"
#include "soccer/run_directory.hpp"

namespace gnp::cli {
namespace {

struct replay_options {
  std::string trace_file;
  std::string out;
  std::string run;
  long long rank = 1;
  bool online = false;
  std::string controller;
  std::string model;
  std::string scenario;
  std::string world;
  std::string on_reach;  ///< empty: respawn
  std::string trace;
  long long episodes = 1;
  std::optional<long long> steps;
  unsigned long long seed = 1;
};

/// What drives the recorded episodes, and where.
struct source {
  nlohmann::json spec;   ///< for the trace's controller.spec
  nlohmann::json graph;  ///< GNP individuals: evo::structure_json of the genome
  sim::controller_ptr controller;
  std::optional<sim::world_def> world;          ///< a run's world
  std::optional<sim::episode_options> episode;  ///< a run's episode settings
};

/// The individual of rank `rank` of a run's newest checkpoint, as the `gnp-run` controller
/// builds it (soccer/gnp_run_controller.hpp), with its genome kept for the graph.
source run_source(const std::string& run, long long rank, bool online) {
  if (rank < 1) throw input_error("--rank", "must be >= 1, got " + std::to_string(rank));
  const soccer::soccer_experiment x = soccer::load_run_experiment(run);
  const soccer::run_population loaded = soccer::load_newest_population(x, run);
  if (static_cast<std::size_t>(rank) > loaded.pop.size())
    throw input_error("--rank", "must be in [1, " + std::to_string(loaded.pop.size()) + "], got " +
                                    std::to_string(rank));
  const evo::gnp_genome& genome =
      loaded.pop[loaded.order[static_cast<std::size_t>(rank) - 1]].genome;
  const evo::rl_options rl = online ? x.soccer->rl() : x.soccer->rl().frozen();
  source s;
  s.spec = {{"run", run},
            {"rank", rank},
            {"online", online},
            {"checkpoint", loaded.checkpoint.filename().string()},
            {"generation", loaded.generation}};
  s.graph = evo::structure_json(genome);
  s.controller = std::make_unique<evo::gnp_program>(*x.space, genome, rl);
  s.world = x.soccer->world();
  s.episode = x.soccer->episode();
  return s;
}

source controller_source(const replay_options& o) {
  const int given = !o.run.empty() + !o.controller.empty() + !o.model.empty();
  if (given != 1)
    throw input_error(o.run.empty() && o.controller.empty() ? "--model" : "--controller",
                      "give exactly one of TRACE.json, --run RUN, --controller ID and "
                      "--model FILE");
  if (!o.run.empty()) {
    if (!o.world.empty())
      throw input_error("--world", "a run is replayed on its own world; drop --world");
    if (!o.on_reach.empty())
      throw input_error("--on-reach", "a run is replayed with its own episode settings");
    return run_source(o.run, o.rank, o.online);
  }
  if (o.rank != 1) throw input_error("--rank", "goes with --run RUN only");
  if (!o.model.empty()) {
    source s;
    s.spec = {{"model", o.model}, {"online", o.online}};
    s.controller = control::load_model(o.model, o.online ? "learning" : "");
    return s;
  }
  const nlohmann::json spec =
      sim::controller_registry().resolve(plugin_flag(o.controller, "--controller"), "--controller");
  if (spec.at("id") == "gnp-run") {
    // The same individual as the controller would run, with its graph.
    const nlohmann::json& p = spec.at("params");
    try {
      return run_source(p.at("run").get<std::string>(), p.at("rank").get<long long>(),
                        p.at("online").get<bool>());
    } catch (const input_error& e) {
      throw input_error("--controller", e.what());
    }
  }
  source s;
  s.spec = spec;
  s.controller = controller_flag(spec);
  return s;
}

sim::trace_document record(const replay_options& o) {
  if (o.scenario.empty())
    throw input_error("--scenario", "is required to record episodes (e.g. close-to-wall-1)");
  if (o.episodes < 1)
    throw input_error("--episodes", "must be >= 1, got " + std::to_string(o.episodes));
  if (o.steps && *o.steps < 1)
    throw input_error("--steps", "must be >= 1, got " + std::to_string(*o.steps));
  if (!o.trace.empty() && sim::trace_writer::format_for(o.trace) != sim::trace_format::json)
    throw input_error("--trace",
                      "a replay's trace is JSON: give a .json file, got \"" + o.trace + "\"");
  source src = controller_source(o);
  replay::recording r;
  r.world = src.world ? *src.world : world_flag(o.world);
  if (src.episode) {
    r.episode = *src.episode;
  } else {
    r.episode.steps = 3600;
    r.episode.on_reach = o.on_reach == "end" ? sim::reach_action::end : sim::reach_action::respawn;
  }
  if (o.steps) r.episode.steps = static_cast<std::uint64_t>(*o.steps);
  r.scenario_spec =
      sim::scenario_registry().resolve(plugin_flag(o.scenario, "--scenario"), "--scenario");
  const sim::scenario_ptr scenario =
      sim::scenario_registry().create(r.scenario_spec, "--scenario", r.world);
  r.scenario = scenario.get();
  r.controller = src.controller.get();
  r.controller_spec = src.spec;
  r.graph = src.graph;
  r.seed = o.seed;
  r.episodes = static_cast<std::uint64_t>(o.episodes);
  std::string text;
  sim::trace_document doc = replay::record_trace(r, o.trace.empty() ? nullptr : &text);
  if (!o.trace.empty()) {
    std::ofstream file(o.trace, std::ios::binary | std::ios::trunc);
    if (!file || !(file << text)) throw input_error("--trace", "cannot write \"" + o.trace + "\"");
  }
  return doc;
}

int run_replay(const replay_options& o) {
  sim::trace_document doc;
  std::filesystem::path out = o.out;
  if (!o.trace_file.empty()) {
    for (const auto& [flag, set] :
         {std::pair{"--run", !o.run.empty()}, std::pair{"--controller", !o.controller.empty()},
          std::pair{"--model", !o.model.empty()}, std::pair{"--scenario", !o.scenario.empty()},
          std::pair{"--trace", !o.trace.empty()}})
      if (set)
        throw input_error(
            flag, "records new episodes; it does not go with a trace file (" + o.trace_file + ")");
    doc = sim::read_trace_file(o.trace_file);
    if (out.empty()) out = std::filesystem::path(o.trace_file).replace_extension(".html");
  } else {
    doc = record(o);
    if (out.empty()) out = "replay.html";
  }
  try {
    replay::write_replay_html(doc, out);
  } catch (const input_error& e) {
    // A page that cannot be built from the trace names the trace; one that cannot be written
    // names the output.
    if (e.where() == out.string() || o.trace_file.empty()) throw;
    throw input_error(o.trace_file, e.what());
  }
  std::size_t steps = 0;
  for (const auto& e : doc.episodes)
    steps += e.steps.size() - 1;
  std::cout << "replay of " << doc.episodes.size() << " episode"
            << (doc.episodes.size() == 1 ? "" : "s") << " (" << steps << " steps) written to "
            << out.string() << " (" << (std::filesystem::file_size(out) + 512) / 1024 << " KiB)\n";
  if (!o.trace.empty()) std::cout << "trace written to " << o.trace << "\n";
  return exit_ok;
}

[[maybe_unused]] const bool replay_registered = [] {
  add_command(
      {"replay", "Write an offline HTML replay of a trace, or of episodes it records first", 48,
       [](CLI::App& app) -> action {
         auto o = std::make_shared<replay_options>();
         app.add_option("trace", o->trace_file, "a JSON trace (gnp sim|eval --trace FILE.json)");
         app.add_option("--out", o->out,
                        "the page to write (default: the trace's name with .html, or "
                        "replay.html)");
         app.add_option("--run", o->run, "record an individual of this run directory");
         app.add_option("--rank", o->rank, "with --run: 1 the fittest (default), 2 the next, ...");
         app.add_option("--controller", o->controller,
                        "record this controller (id or {\"id\":..., \"params\":{...}})");
         app.add_option("--model", o->model, "record a trained model file (gnp train --out)");
         app.add_flag("--online", o->online, "keep learning while recording (models, GNP-RL)");
         app.add_option("--scenario", o->scenario, "scenario id or JSON plug-in reference");
         app.add_option("--episodes", o->episodes, "episodes to record (default 1)");
         app.add_option("--steps", o->steps,
                        "control steps per episode (default: the run's, else 3600)");
         app.add_option("--seed", o->seed, "run seed of the recorded episodes (default 1)");
         app.add_option("--world", o->world, "world definition JSON (not with --run)");
         app.add_option("--on-reach", o->on_reach, "respawn (default) or end (not with --run)")
             ->check(CLI::IsMember({"respawn", "end"}));
         app.add_option("--trace", o->trace, "also keep the recorded trace (.json)");
         return [o] { return run_replay(*o); };
       }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli

// `gnp eval --controller ID | --model FILE [--online] [--scenario ID] [--episodes N] [--steps N]
//           [--seed S] [--trace FILE] [--json] [--world FILE] [--on-reach respawn|end]
//           [--threads N]`
// `gnp eval RUN [--top K] [--scenario ID] [--episodes N] [--seed S] [--online] [--json]
//           [--threads N]`
//
// Evaluates a controller over a batch of episodes and reports the metrics averaged over them
// (see sim/metrics.hpp for the definitions). The default scenario is the held-out `test-set`,
// one episode per start. With a run directory, the K fittest individuals of its newest
// checkpoint are tested on the test battery (soccer/test_battery.hpp) with the run's seed (or
// --seed) as the test seed: what the run's after-run test and `gnp compare` measure
// (soccer/run_evaluation.hpp).
//
// The controller path is laid out in three steps: `resolve_controller` (a registered id or a
// trained model file), `evaluate` (runs the batch) and `report` (prints it).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/command.hpp"
#include "cli/flag_values.hpp"
#include "control/model.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "soccer/run_evaluation.hpp"
#include "soccer/test_battery.hpp"

namespace gnp::cli {
namespace {

struct eval_options {
  std::string run;
  std::string controller;
  std::string model;
  long long top = 5;
  bool online = false;
  std::string scenario = "test-set";
  std::string world;
  std::string trace;
  std::string on_reach = "respawn";
  long long episodes = 0;  ///< 0: one per start of a fixed scenario, else 20
  long long steps = 3600;
  std::optional<unsigned long long> seed;  ///< null: 1, or with a run directory the run's
  int threads = 0;
  bool json = false;
};

/// The controller to evaluate and how to describe it in the report.
struct controller_source {
  nlohmann::json description;
  sim::controller_ptr controller;
};

controller_source resolve_controller(const eval_options& o) {
  if (!o.model.empty()) {
    if (!o.controller.empty())
      throw input_error("--model", "give either --model or --controller, not both");
    return {{{"model", o.model}, {"online", o.online}},
            control::load_model(o.model, o.online ? "learning" : "")};
  }
  if (o.controller.empty())
    throw input_error("--controller",
                      "is required (a registered controller id), or give --model "
                      "FILE or a run directory");
  const nlohmann::json spec =
      sim::controller_registry().resolve(plugin_flag(o.controller, "--controller"), "--controller");
  return {spec, controller_flag(spec)};
}

struct eval_batch {
  sim::world_def world;
  sim::episode_options options;
  nlohmann::json scenario_spec;
  sim::scenario_ptr scenario;
  std::uint64_t episodes = 0;
};

eval_batch resolve_batch(const eval_options& o) {
  if (o.steps < 1) throw input_error("--steps", "must be >= 1, got " + std::to_string(o.steps));
  if (o.steps > sim::max_episode_steps)
    throw input_error("--steps", "must be <= " + std::to_string(sim::max_episode_steps) + ", got " +
                                     std::to_string(o.steps));
  if (o.episodes < 0)
    throw input_error("--episodes", "must be >= 1, got " + std::to_string(o.episodes));
  if (o.episodes > sim::max_episodes)
    throw input_error("--episodes", "must be <= " + std::to_string(sim::max_episodes) + ", got " +
                                        std::to_string(o.episodes));
  if (o.threads < 0)
    throw input_error("--threads", "must be >= 0, got " + std::to_string(o.threads));
  eval_batch b;
  b.world = world_flag(o.world);
  b.options.steps = static_cast<std::uint64_t>(o.steps);
  b.options.on_reach = o.on_reach == "end" ? sim::reach_action::end : sim::reach_action::respawn;
  b.scenario_spec =
      sim::scenario_registry().resolve(plugin_flag(o.scenario, "--scenario"), "--scenario");
  b.scenario = sim::scenario_registry().create(b.scenario_spec, "--scenario", b.world);
  // The test battery's rule, with 20 episodes where a controller has no problem of its own.
  b.episodes = soccer::test_episodes(
      *b.scenario,
      o.episodes > 0 ? std::optional<std::size_t>(static_cast<std::size_t>(o.episodes))
                     : std::nullopt,
      20);
  return b;
}

std::vector<sim::episode_metrics> evaluate(const controller_source& src, const eval_batch& b,
                                           const eval_options& o) {
  const sim::controller& controller = *src.controller;
  if (o.trace.empty())
    return sim::run_episodes(b.world, b.options, *b.scenario, controller, o.seed.value_or(1), 0,
                             b.episodes, o.threads);
  const sim::trace_format format = sim::trace_writer::format_for(o.trace);
  std::ofstream file(o.trace);
  if (!file) throw input_error("--trace", "cannot write \"" + o.trace + "\"");
  sim::trace_writer trace(file, format,
                          {sim::to_json(b.world),
                           sim::to_json(b.options),
                           b.scenario_spec,
                           {{"spec", src.description}},
                           o.seed.value_or(1)});
  sim::episode_runner runner(b.world, b.options);
  sim::episode_hooks hooks;
  hooks.trace = &trace;
  std::vector<sim::episode_metrics> out;
  for (std::uint64_t i = 0; i < b.episodes; ++i) {
    const sim::controller_ptr c = controller.clone();
    trace.describe_actions_of(c.get());
    out.push_back(runner.run(*b.scenario, *c, o.seed.value_or(1), i, hooks));
    trace.end_episode(out.back());
  }
  trace.describe_actions_of(nullptr);
  trace.finish();
  return out;
}

void report(const controller_source& src, const eval_batch& b, const eval_options& o,
            const std::vector<sim::episode_metrics>& results) {
  const nlohmann::json summary = sim::summarize(results);
  if (o.json) {
    nlohmann::json per_episode = nlohmann::json::array();
    for (const auto& m : results)
      per_episode.push_back(sim::to_json(m));
    std::cout << dump_pretty({{"command", "eval"},
                              {"controller", src.description},
                              {"scenario", b.scenario_spec},
                              {"world", sim::to_json(b.world)},
                              {"episode", sim::to_json(b.options)},
                              {"seed", o.seed.value_or(1)},
                              {"summary", summary},
                              {"per_episode", per_episode}});
    return;
  }
  std::cout << "controller " << src.description.dump() << "\nscenario " << b.scenario_spec.dump()
            << "\n"
            << b.episodes << " episodes of " << b.options.steps << " steps, seed "
            << o.seed.value_or(1) << "; means per episode:\n";
  const char* keys[] = {"balls_reached", "mean_time_to_reach_s", "mean_abs_ball_angle_deg",
                        "wall_contacts", "wall_contact_steps",   "close_to_wall_steps",
                        "ball_contacts", "mean_speed_mps",       "reversals",
                        "distance_m"};
  for (const char* k : keys) {
    const nlohmann::json& v = summary.at(k);
    char line[128];
    if (v.is_null())
      std::snprintf(line, sizeof line, "  %-24s %12s\n", k, "-");
    else
      std::snprintf(line, sizeof line, "  %-24s %12.4f\n", k, v.get<double>());
    std::cout << line;
  }
  if (!o.trace.empty()) std::cout << "trace written to " << o.trace << "\n";
}

int run_top_k(const eval_options& o) {
  if (!o.controller.empty() || !o.model.empty())
    throw input_error("RUN",
                      "a run directory is evaluated on its own, without --controller/--model");
  if (o.top < 1) throw input_error("--top", "must be >= 1, got " + std::to_string(o.top));
  if (o.episodes < 0)
    throw input_error("--episodes", "must be >= 1, got " + std::to_string(o.episodes));
  soccer::top_k_options opts;
  opts.k = static_cast<std::size_t>(o.top);
  opts.scenario = plugin_flag(o.scenario, "--scenario");
  if (o.episodes > 0) opts.episodes = static_cast<std::size_t>(o.episodes);
  opts.seed = o.seed;
  opts.online = o.online;
  opts.threads = o.threads;
  const soccer::top_k_result r = soccer::evaluate_top_k(o.run, opts);
  const nlohmann::json j = r.to_json();
  if (o.json) {
    std::cout << dump_pretty(j);
    return exit_ok;
  }
  std::cout << "run " << o.run << ", checkpoint " << r.checkpoint.filename().string()
            << " (generation " << r.generation << "), scenario " << r.scenario.dump() << ", "
            << r.episodes << " episodes, test seed " << r.seed
            << (o.online ? ", learning online" : "") << "\n";
  std::printf("  %4s %14s %12s %12s %10s %12s %12s %12s\n", "rank", "id", "train fit", "test fit",
              "balls", "mean|angle|", "close steps", "wall hits");
  for (const auto& row : j.at("rows")) {
    const auto& m = row.at("metrics");
    auto num = [&](const char* key) {
      return m.contains(key) && m.at(key).is_number() ? m.at(key).get<double>() : NAN;
    };
    std::printf(
        "  %4d %14llu %12.5g %12.5g %10.2f %12.2f %12.1f %12.2f\n", row.at("rank").get<int>(),
        row.at("id").get<unsigned long long>(),
        row.at("training_fitness").is_number() ? row.at("training_fitness").get<double>() : NAN,
        row.at("test_fitness").is_number() ? row.at("test_fitness").get<double>() : NAN,
        num("balls_reached"), num("mean_abs_ball_angle_deg"), num("close_to_wall_steps"),
        num("wall_contacts"));
  }
  std::cout << "(per-episode means)\n";
  return exit_ok;
}

int run_eval(const eval_options& o) {
  if (!o.run.empty()) return run_top_k(o);
  const controller_source src = resolve_controller(o);
  const eval_batch batch = resolve_batch(o);
  report(src, batch, o, evaluate(src, batch, o));
  return exit_ok;
}

[[maybe_unused]] const bool eval_registered = [] {
  add_command({"eval", "Evaluate a controller over episodes and report averaged metrics", 45,
               [](CLI::App& app) -> action {
                 auto o = std::make_shared<eval_options>();
                 app.add_option("run", o->run, "a run directory: test its top individuals");
                 app.add_option("--top", o->top, "with a run directory: how many (default 5)");
                 app.add_option("--controller", o->controller,
                                "controller id or {\"id\":..., \"params\":{...}}");
                 app.add_option("--model", o->model, "a trained model file (gnp train --out)");
                 app.add_flag("--online", o->online,
                              "keep learning during the test (models, GNP-RL individuals)");
                 app.add_option("--scenario", o->scenario, "scenario id (default test-set)");
                 app.add_option("--episodes", o->episodes,
                                "episodes (default: one per test-set start, else 20)");
                 app.add_option("--steps", o->steps, "control steps per episode (default 3600)");
                 app.add_option("--seed", o->seed,
                                "episode seed (default 1; with a run directory, the test seed: "
                                "default the run's)");
                 app.add_option("--trace", o->trace, "write a per-step trace (.csv or .json)");
                 app.add_option("--world", o->world, "world definition JSON (default: FIRA small)");
                 app.add_option("--on-reach", o->on_reach, "respawn (default) or end")
                     ->check(CLI::IsMember({"respawn", "end"}));
                 app.add_option("--threads", o->threads, "threads without --trace (0: all)");
                 app.add_flag("--json", o->json, "print JSON instead of a table");
                 return [o] { return run_eval(*o); };
               }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli

// `gnp sim --controller ID --scenario ID | --start FILE --steps N [--episodes E] [--seed S]
//          [--trace FILE] [--json] [--world FILE] [--on-reach respawn|end] [--threads N]`
//
// Runs episodes of a registered controller and prints each episode's metrics: a table on
// stdout, or one JSON document with --json. --controller and --scenario take an id or a JSON
// plug-in reference ({"id": ..., "params": {...}}).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/command.hpp"
#include "cli/flag_values.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "sim/scenarios/fixed.hpp"

namespace gnp::cli {
namespace {

struct sim_options {
  std::string controller;
  std::string scenario;
  std::string start;
  std::string world;
  std::string trace;
  std::string on_reach = "respawn";
  long long steps = 0;
  long long episodes = 1;
  unsigned long long seed = 1;
  int threads = 0;
  bool json = false;
};

std::string format_number(double x, const char* fmt) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

void print_table(const std::vector<sim::episode_metrics>& all, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%7s %7s %7s %10s %10s %8s %8s %8s %9s %10s\n", "episode",
                "steps", "reached", "ttr_s", "|angle|", "walls", "close", "speed", "reversals",
                "distance_m");
  out << line;
  for (const auto& m : all) {
    std::snprintf(
        line, sizeof line, "%7llu %7llu %7llu %10s %10.3f %8llu %8llu %8.3f %9llu %10.3f\n",
        static_cast<unsigned long long>(m.episode_index), static_cast<unsigned long long>(m.steps),
        static_cast<unsigned long long>(m.balls_reached),
        format_number(m.mean_time_to_reach_s(), "%.3f").c_str(), m.mean_abs_ball_angle_deg(),
        static_cast<unsigned long long>(m.wall_contacts),
        static_cast<unsigned long long>(m.close_to_wall_steps), m.mean_speed_mps(),
        static_cast<unsigned long long>(m.reversals), m.distance_m);
    out << line;
  }
}

int run_sim(const sim_options& o) {
  if (o.steps < 1) throw input_error("--steps", "must be >= 1, got " + std::to_string(o.steps));
  if (o.steps > sim::max_episode_steps)
    throw input_error("--steps", "must be <= " + std::to_string(sim::max_episode_steps) + ", got " +
                                     std::to_string(o.steps));
  if (o.episodes < 1)
    throw input_error("--episodes", "must be >= 1, got " + std::to_string(o.episodes));
  if (o.episodes > sim::max_episodes)
    throw input_error("--episodes", "must be <= " + std::to_string(sim::max_episodes) + ", got " +
                                        std::to_string(o.episodes));
  if (o.threads < 0)
    throw input_error("--threads", "must be >= 0, got " + std::to_string(o.threads));
  if (o.scenario.empty() == o.start.empty())
    throw input_error("--scenario", "give exactly one of --scenario ID and --start FILE");

  const sim::world_def world = world_flag(o.world);
  sim::episode_options options;
  options.steps = static_cast<std::uint64_t>(o.steps);
  options.on_reach = o.on_reach == "end" ? sim::reach_action::end : sim::reach_action::respawn;

  const nlohmann::json controller_spec =
      sim::controller_registry().resolve(plugin_flag(o.controller, "--controller"), "--controller");
  const sim::controller_ptr controller = controller_flag(controller_spec);
  nlohmann::json scenario_spec;
  sim::scenario_ptr scenario;
  if (!o.start.empty()) {
    const sim::start_state start = sim::load_start_file(o.start, world);
    scenario = std::make_unique<sim::fixed_scenario>(world, start);
    scenario_spec = {{"id", "fixed"}, {"params", {{"start", sim::to_json(start)}}}};
  } else {
    scenario_spec =
        sim::scenario_registry().resolve(plugin_flag(o.scenario, "--scenario"), "--scenario");
    scenario = sim::scenario_registry().create(scenario_spec, "--scenario", world);
  }

  std::vector<sim::episode_metrics> results;
  if (!o.trace.empty()) {
    // A trace is one ordered stream, so traced episodes run one after another.
    const sim::trace_format format = sim::trace_writer::format_for(o.trace);
    std::ofstream file(o.trace);
    if (!file) throw input_error("--trace", "cannot write \"" + o.trace + "\"");
    sim::trace_writer trace(file, format,
                            {sim::to_json(world),
                             sim::to_json(options),
                             scenario_spec,
                             {{"spec", controller_spec}},
                             o.seed});
    sim::episode_runner runner(world, options);
    sim::episode_hooks hooks;
    hooks.trace = &trace;
    for (long long i = 0; i < o.episodes; ++i) {
      const sim::controller_ptr c = controller->clone();
      trace.describe_actions_of(c.get());
      results.push_back(runner.run(*scenario, *c, o.seed, static_cast<std::uint64_t>(i), hooks));
      trace.end_episode(results.back());
    }
    trace.describe_actions_of(nullptr);
    trace.finish();
  } else {
    results = sim::run_episodes(world, options, *scenario, *controller, o.seed, 0,
                                static_cast<std::uint64_t>(o.episodes), o.threads);
  }

  if (o.json) {
    nlohmann::json episodes = nlohmann::json::array();
    for (const auto& m : results)
      episodes.push_back(sim::to_json(m));
    const nlohmann::json doc = {{"command", "sim"},
                                {"controller", controller_spec},
                                {"scenario", scenario_spec},
                                {"world", sim::to_json(world)},
                                {"episode", sim::to_json(options)},
                                {"seed", o.seed},
                                {"episodes", episodes}};
    std::cout << dump_pretty(doc);
  } else {
    std::cout << "controller " << controller_spec.dump() << ", scenario "
              << (o.start.empty() ? scenario_spec.dump() : "start file " + o.start) << ", seed "
              << o.seed << ", " << o.steps << " steps\n";
    print_table(results, std::cout);
    if (!o.trace.empty()) std::cout << "trace written to " << o.trace << "\n";
  }
  return exit_ok;
}

[[maybe_unused]] const bool sim_registered = [] {
  add_command({"sim", "Run the field simulator with a controller and print episode metrics", 40,
               [](CLI::App& app) -> action {
                 auto o = std::make_shared<sim_options>();
                 app.add_option("--controller", o->controller,
                                "controller id or {\"id\":..., \"params\":{...}}")
                     ->required();
                 app.add_option("--scenario", o->scenario, "scenario id or JSON plug-in reference");
                 app.add_option("--start", o->start, "a start file (robot pose, ball position)");
                 app.add_option("--steps", o->steps, "control steps per episode (60 per second)")
                     ->required();
                 app.add_option("--episodes", o->episodes, "number of episodes (default 1)");
                 app.add_option("--seed", o->seed, "run seed (default 1)");
                 app.add_option("--trace", o->trace, "write a per-step trace (.csv or .json)");
                 app.add_option("--world", o->world, "world definition JSON (default: FIRA small)");
                 app.add_option("--on-reach", o->on_reach, "respawn (default) or end")
                     ->check(CLI::IsMember({"respawn", "end"}));
                 app.add_option("--threads", o->threads, "threads without --trace (0: all)");
                 app.add_flag("--json", o->json, "print JSON instead of a table");
                 return [o] { return run_sim(*o); };
               }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli

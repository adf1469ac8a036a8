#include "compare/run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <ostream>
#include <sstream>

#include "compare/plan.hpp"
#include "compare/report.hpp"
#include "control/model_store.hpp"
#include "control/trainer.hpp"
#include "core/error.hpp"
#include "core/experiment.hpp"
#include "core/json_io.hpp"
#include "core/run_lock.hpp"
#include "core/signals.hpp"
#include "evo/graph_export.hpp"
#include "replay/replay_page.hpp"
#include "replay/trace_recording.hpp"
#include "sim/trace.hpp"
#include "soccer/gnp_run_controller.hpp"
#include "soccer/run_directory.hpp"

namespace gnp::compare {

using nlohmann::json;
namespace fs = std::filesystem;

suite_test::suite_test(const compare_config& c) : space(json::object()) {
  owner = problem_registry<evo::gnp_genome>().create(c.scoring_problem, "scoring.problem", space);
  scoring = dynamic_cast<const soccer::soccer_problem*>(owner.get());
  if (scoring == nullptr) throw input_error("scoring.problem.id", "must be the soccer problem");
  battery = std::make_unique<soccer::test_battery>(*scoring, c.scenarios, c.test_episodes,
                                                   "test.scenarios");
}

namespace {

std::uint64_t stats_evaluations(const fs::path& stats_csv) {
  std::istringstream in(read_text_file(stats_csv));
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  // The second column: generation,evaluations,...
  const auto a = last.find(',');
  const auto b = last.find(',', a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw std::runtime_error(stats_csv.string() + ": no generation row");
  return std::stoull(last.substr(a + 1, b - a - 1));
}

// Simulated steps: every evaluation runs the problem's episodes in full when the ball respawns
// on a reach (the configs here), plus the steps that trained the run's node models.
json evolve_cost(const fs::path& run_dir) {
  const json config = read_json_file(run_dir / "config.json");
  const std::uint64_t evaluations = stats_evaluations(run_dir / "stats.csv");
  const json& p = config.at("problem").at("params");
  const sim::episode_options ep = sim::episode_options_from_json(p.at("episode"), "episode");
  const auto episodes = p.at("episodes").get<std::uint64_t>();
  std::uint64_t node_steps = 0;
  if (fs::exists(run_dir / "models")) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(run_dir / "models"))
      if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const json m = read_json_file(f);
      if (m.contains("training") && m.at("training").contains("steps"))
        node_steps += m.at("training").at("steps").get<std::uint64_t>();
    }
  }
  return {{"evaluations", evaluations},
          {"simulated_steps", evaluations * episodes * ep.steps + node_steps},
          {"node_training_steps", node_steps}};
}

int evolve(const compare_options& o, const method_seed& ms, model_source& shared,
           std::ostream& log) {
  const std::string file = ms.method->config.string();
  json resolved;
  try {
    resolved = resolve_config(ms.inputs.at("config"));
  } catch (const input_error& e) {
    throw e.in_file(file);
  }
  run_request request;
  request.settings.dir = ms.dir / "run";
  request.settings.quiet = o.quiet;
  request.threads = o.threads;
  // The run's models are copied into its own models/ from the store the report's runs share.
  request.models = &shared;
  soccer::run_or_resume_options ro;
  ro.start = soccer::run_start::resume_or_fresh;
  ro.log = o.quiet ? nullptr : &log;
  ro.warnings = &log;
  try {
    return soccer::run_or_resume(resolved, request, ro);
  } catch (const input_error& e) {
    throw e.in_file(file);
  }
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

/// The CSV trace of each traced scenario's first episode and, beside it, its `gnp replay` page
/// (the same episode: the battery's episode seed and index 0), with the graph of an evolved best.
void write_traces(const soccer::test_battery& battery, const std::vector<std::string>& which,
                  const sim::controller& controller, const json& spec, const json& graph,
                  std::uint64_t seed, const fs::path& dir) {
  if (which.empty()) return;
  fs::create_directories(dir);
  for (std::size_t s = 0; s < battery.size(); ++s) {
    const std::string& id = battery.scenario_id(s);
    if (std::find(which.begin(), which.end(), id) == which.end()) continue;
    std::ostringstream text;
    {
      sim::trace_writer trace(text, sim::trace_format::csv);
      battery.trace_first_episode(s, controller, seed, trace);
      trace.finish();
    }
    write_file_atomic(dir / (id + ".csv"), text.str());
    replay::recording r;
    r.world = battery.scoring().world();
    r.episode = battery.scoring().episode();
    r.scenario = &battery.scenario(s);
    r.controller = &controller;
    r.scenario_spec = battery.scenario_ref(s);
    r.controller_spec = spec;
    r.graph = graph;
    r.seed = soccer::battery_episode_seed(seed);
    replay::write_replay_html(replay::record_trace(r), dir / (id + ".html"));
  }
}

int make_method_seed(const compare_config& c, const compare_options& o, const suite_test& st,
                     const method_seed& ms, model_source& models, std::ostream& log) {
  // Inputs that differ from those of an earlier attempt make everything in the folder stale;
  // the same inputs let an interrupted evolution resume.
  const json earlier = read_if_valid(ms.dir / "inputs.json");
  if (!earlier.is_object() || earlier.value("sha256", "") != ms.key) fs::remove_all(ms.dir);
  fs::remove(ms.dir / "test.json");
  fs::create_directories(ms.dir);
  write_file_atomic(ms.dir / "inputs.json",
                    dump_pretty({{"sha256", ms.key}, {"inputs", ms.inputs}}));
  const auto t0 = std::chrono::steady_clock::now();
  const compare_method& m = *ms.method;
  sim::controller_ptr controller;
  json cost;
  json made;
  switch (m.kind) {
    case method_kind::controller:
      controller = sim::controller_registry().create(m.controller, "controller");
      controller->bind_models(models);
      cost = {{"evaluations", 0}, {"simulated_steps", 0}};
      made = {{"controller", m.controller}};
      break;
    case method_kind::train: {
      control::train_config tc;
      try {
        tc = control::train_config::from_json(ms.inputs.at("config"));
      } catch (const input_error& e) {
        throw e.in_file(m.config.string());
      }
      std::vector<control::train_result> runs;
      runs.push_back(control::train(tc, tc.seed));
      const control::train_result& r = runs.front();
      write_file_atomic(ms.dir / "model.json", dump_pretty(r.model));
      write_file_atomic(ms.dir / "curve.csv", control::curve_csv(runs));
      cost = {{"evaluations", 0}, {"simulated_steps", r.steps}, {"episodes", r.episodes}};
      controller = std::move(runs.front().controller);
      made = {{"model", "model.json"}, {"curve", "curve.csv"}};
      break;
    }
    case method_kind::evolve: {
      const int status = evolve(o, ms, models, log);
      if (status != 0) return status;
      controller = soccer::run_individual_controller(ms.dir / "run", 1, false);
      cost = evolve_cost(ms.dir / "run");
      made = {{"run", "run"}};
      break;
    }
  }
  const auto runs = st.battery->run({controller.get()}, ms.seed, o.threads);
  json test = json::object();
  json scenarios = json::array();
  for (const soccer::test_scope& scope : st.battery->scopes(runs.front())) {
    if (scope.scenario == "all")
      test["all"] = scope.to_json();
    else
      scenarios.push_back(scope.to_json());
  }
  test["scenarios"] = scenarios;
  if (ms.first_seed) {
    json graph;
    if (m.kind == method_kind::evolve) {
      const soccer::soccer_experiment x = soccer::load_run_experiment(ms.dir / "run");
      const soccer::run_population loaded = soccer::load_newest_population(x, ms.dir / "run");
      graph = evo::structure_json(loaded.pop[loaded.order.front()].genome);
    }
    const json spec = {{"method", m.name}, {"seed", ms.seed}};
    write_traces(*st.battery, c.traces, *controller, spec, graph, ms.seed, ms.dir / "traces");
  }
  const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
  write_file_atomic(ms.dir / "timing.json",
                    dump_pretty({{"seconds", dt.count()},
                                 {"note",
                                  "wall time of the invocation that finished it; not "
                                  "deterministic"}}));
  test["format"] = test_format;
  test["version"] = report_format_version;
  test["method"] = m.name;
  test["kind"] = kind_name(m.kind);
  test["seed"] = ms.seed;
  test["inputs_sha256"] = ms.key;
  test["cost"] = cost;
  test["made"] = made;
  write_file_atomic(ms.dir / "test.json", dump_pretty(test));
  if (!o.quiet) {
    const json& f = test.at("all").at("fitness");
    log << "gnp compare: " << m.name << " seed " << ms.seed << ": done in "
        << seconds_text(dt.count()) << ", fitness "
        << format_double(f.is_number() ? f.get<double>() : std::numeric_limits<double>::quiet_NaN())
        << "\n";
  }
  return 0;
}

}  // namespace

int run_compare(const compare_config& c, const compare_options& o, std::ostream& log) {
  std::error_code ec;
  fs::create_directories(o.out / "methods", ec);
  if (ec) throw input_error("--out", "cannot create " + o.out.string() + ": " + ec.message());
  // Two compares of one report would race on its summary files and method-seed folders.
  const run_lock lock(o.out, "gnp compare --out " + o.out.string());
  const suite_test st(c);
  const auto plan = make_plan(c, o.out);
  // Node models of one seed are trained once for every method whose library names them.
  control::model_store models(o.out / "models", o.quiet ? nullptr : &log);
  const std::size_t total = c.methods.size() * c.seeds.size();
  std::size_t done = 0;
  for (const auto& seeds : plan)
    for (const auto& ms : seeds) {
      ++done;
      std::string what = "[";
      what.append(std::to_string(done)).append("/").append(std::to_string(total)).append("] ");
      what.append(ms.method->name).append(" seed ").append(std::to_string(ms.seed));
      if (finished(ms)) {
        if (!o.quiet) log << "gnp compare: " << what << ": done before, kept\n";
        continue;
      }
      if (stop_signal() != 0) return 128 + stop_signal();
      if (!o.quiet) log << "gnp compare: " << what << ": " << kind_name(ms.method->kind) << "\n";
      const int status = make_method_seed(c, o, st, ms, models, log);
      if (status != 0) {
        log << "gnp compare: stopped; run the same command again to continue\n";
        return status;
      }
    }
  write_report(c, o, *st.battery, plan);
  return 0;
}

}  // namespace gnp::compare

#include "soccer/final_test.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/after_run.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "soccer/run_directory.hpp"
#include "soccer/test_battery.hpp"

namespace gnp::soccer {
namespace {

nlohmann::json default_scenarios() {
  return {"test-set", "close-to-wall-1", "close-to-wall-2", "close-to-wall-3", "close-to-wall-4"};
}

const schema& test_schema() {
  static const schema s = [] {
    schema t;
    t.any("scenarios", default_scenarios(), "test scenarios: ids or {id, params}");
    t.add({"episodes",
           param_type::integer,
           nullptr,
           1.0,
           1e6,
           {},
           "episodes per scenario; null: its distinct starts (else the problem's episodes)",
           false,
           true});
    t.any("references", nlohmann::json::array(),
          "controllers tested on the same starts: [{name, controller}, ...]");
    return t;
  }();
  return s;
}

nlohmann::json refine(nlohmann::json p, const std::string& path) {
  const auto& sc = p.at("scenarios");
  if (!sc.is_array() || sc.empty())
    throw input_error(join_path(path, "scenarios"), "must be a non-empty array");
  for (std::size_t i = 0; i < sc.size(); ++i)
    p["scenarios"][i] =
        sim::scenario_registry().resolve(sc[i], join_path(join_path(path, "scenarios"), i));
  const auto& refs = p.at("references");
  if (!refs.is_array()) throw input_error(join_path(path, "references"), "must be an array");
  for (std::size_t i = 0; i < refs.size(); ++i) {
    const std::string rpath = join_path(join_path(path, "references"), i);
    const auto& r = refs[i];
    if (!r.is_object() || !r.contains("name") || !r.at("name").is_string() ||
        r.at("name").get<std::string>().empty() || r.at("name") == "best")
      throw input_error(join_path(rpath, "name"),
                        "each reference needs a non-empty name other than \"best\"");
    for (const auto& [key, value] : r.items())
      if (key != "name" && key != "controller")
        throw input_error(join_path(rpath, key), "unknown key (known: name, controller)");
    if (!r.contains("controller")) throw input_error(join_path(rpath, "controller"), "is required");
    p["references"][i]["controller"] =
        sim::controller_registry().resolve(r.at("controller"), join_path(rpath, "controller"));
  }
  return p;
}

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace

soccer_test_options soccer_test_options::from_params(const nlohmann::json& params) {
  soccer_test_options o;
  for (const auto& s : params.at("scenarios"))
    o.scenarios.push_back(s);
  if (!params.at("episodes").is_null()) o.episodes = params.at("episodes").get<std::size_t>();
  for (const auto& r : params.at("references"))
    o.references.push_back({r.at("name").get<std::string>(), r.at("controller")});
  return o;
}

soccer_test_report run_soccer_test(const std::filesystem::path& run_dir,
                                   const soccer_test_options& o) {
  const soccer_experiment x = load_run_experiment(run_dir);
  const run_population loaded = load_newest_population(x, run_dir);
  if (loaded.pop.empty()) throw input_error(loaded.checkpoint.string(), "empty population");
  const auto& best = loaded.pop[loaded.order.front()];
  soccer_test_report report;
  report.seed = x.config.at("seed").get<std::uint64_t>();
  report.generation = loaded.generation;
  report.best_id = best.id;
  report.best_training_fitness = best.fitness;

  const test_battery battery(*x.soccer, o.scenarios, o.episodes, "scenarios");
  // Built once, here, so models they train are trained once; the battery drives clones.
  std::vector<sim::controller_ptr> owned;
  owned.push_back(test_program(*x.space, best.genome, x.soccer->rl(), false));
  for (const auto& r : o.references) {
    owned.push_back(sim::controller_registry().create(r.controller, r.name));
    owned.back()->bind_models(*x.models);
  }
  std::vector<const sim::controller*> controllers;
  for (const auto& c : owned)
    controllers.push_back(c.get());
  const auto runs = battery.run(controllers, report.seed, o.threads);
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    const std::string name = c == 0 ? "best" : o.references[c - 1].name;
    for (const test_scope& scope : battery.scopes(runs[c]))
      report.cells.push_back({name, scope.scenario, scope.episodes, scope.fitness, scope.metrics});
  }
  return report;
}

nlohmann::json soccer_test_report::to_json() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : cells)
    rows.push_back({{"controller", c.controller},
                    {"scenario", c.scenario},
                    {"episodes", c.episodes},
                    {"fitness", c.fitness},
                    {"metrics", c.metrics}});
  return {{"seed", seed},
          {"generation", generation},
          {"best_id", best_id},
          {"best_training_fitness", detail::number_or_null(best_training_fitness)},
          {"rows", rows}};
}

namespace {
const char* const metric_keys[] = {"balls_reached", "mean_abs_ball_angle_deg", "wall_contacts",
                                   "close_to_wall_steps", "mean_speed_mps"};

double metric(const nlohmann::json& m, const char* key) {
  const auto& v = m.at(key);
  return v.is_number() ? v.get<double>() : 0.0;
}
}  // namespace

std::string soccer_test_report::to_csv() const {
  std::ostringstream os;
  os << "controller,scenario,episodes,fitness";
  for (const char* k : metric_keys)
    os << "," << k;
  os << "\n";
  for (const auto& c : cells) {
    os << c.controller << "," << c.scenario << "," << c.episodes << "," << format_double(c.fitness);
    for (const char* k : metric_keys)
      os << "," << format_double(metric(c.metrics, k));
    os << "\n";
  }
  return os.str();
}

std::string soccer_test_report::to_table() const {
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %-16s %4s %9s %7s %8s %8s %9s %6s\n", "controller",
                "scenario", "eps", "fitness", "balls", "|angle|", "contacts", "close-wall",
                "speed");
  os << line;
  for (const auto& c : cells) {
    std::snprintf(line, sizeof line, "%-16s %-16s %4zu %9s %7s %8s %8s %9s %6s\n",
                  c.controller.c_str(), c.scenario.c_str(), c.episodes, fixed(c.fitness, 3).c_str(),
                  fixed(metric(c.metrics, "balls_reached"), 2).c_str(),
                  fixed(metric(c.metrics, "mean_abs_ball_angle_deg"), 1).c_str(),
                  fixed(metric(c.metrics, "wall_contacts"), 2).c_str(),
                  fixed(metric(c.metrics, "close_to_wall_steps"), 1).c_str(),
                  fixed(metric(c.metrics, "mean_speed_mps"), 3).c_str());
    os << line;
  }
  os << "(per episode: balls reached, wall contacts, close-to-wall steps; |angle| in degrees, "
        "speed in m/s)\n";
  return os.str();
}

namespace {

class soccer_test_step final : public after_run_step {
 public:
  explicit soccer_test_step(soccer_test_options o) : m_options(std::move(o)) {}

  void run(const after_run_context& ctx) const override {
    soccer_test_options o = m_options;
    o.threads = ctx.threads;
    const soccer_test_report report = run_soccer_test(ctx.dir, o);
    write_file_atomic(ctx.dir / "final_test.json", dump_pretty(report.to_json()));
    write_file_atomic(ctx.dir / "final_test.csv", report.to_csv());
    ctx.out << "Test of the fittest individual of generation " << report.generation << " (id "
            << report.best_id << ") and the references, on the same starts (test seed "
            << report.seed << "):\n"
            << report.to_table();
    if (!ctx.quiet)
      std::cerr << "gnp: test written to " << (ctx.dir / "final_test.json").string() << " and "
                << (ctx.dir / "final_test.csv").string() << "\n";
  }

 private:
  soccer_test_options m_options;
};

[[maybe_unused]] const bool final_test_registered = [] {
  after_run_registry().add(
      {"soccer-test",
       "tests a soccer run's fittest individual and reference controllers on the same starts",
       test_schema(),
       [](const nlohmann::json& p) -> after_run_ptr {
         return std::make_unique<soccer_test_step>(soccer_test_options::from_params(p));
       },
       refine});
  return true;
}();

}  // namespace
}  // namespace gnp::soccer

#include "fitness/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "control/model_cache.hpp"
#include "control/trainer.hpp"
#include "core/checkpoint.hpp"
#include "core/error.hpp"
#include "core/experiment.hpp"
#include "core/json_io.hpp"
#include "core/parallel.hpp"
#include "core/problem.hpp"
#include "core/registry.hpp"
#include "core/rng.hpp"
#include "core/schema.hpp"
#include "core/sha256.hpp"
#include "core/signals.hpp"
#include "evo/gnp_space.hpp"
#include "fitness/run_controller.hpp"
#include "fitness/soccer_problem.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"
#include "sim/trace.hpp"

namespace gnp::fitness {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr const char* test_format = "gnp.compare-test";
constexpr const char* summary_format = "gnp.compare-summary";
constexpr int format_version = 1;
const char* const feature_keys[] = {"multi_behaviour", "calibration", "online_learning",
                                    "trained_nodes", "extra_stage"};

json default_scenarios() {
  return {"test-set", "close-to-wall-1", "close-to-wall-2", "close-to-wall-3", "close-to-wall-4"};
}

json default_traces() {
  return {"close-to-wall-1", "close-to-wall-2", "close-to-wall-3", "close-to-wall-4"};
}

param_spec nullable_integer(const char* name, double min, const char* doc) {
  return {name, param_type::integer, nullptr, min, std::nullopt, {}, doc, false, true};
}

const schema& top_schema() {
  static const schema s = [] {
    schema t;
    t.string("description", "", {}, "free text");
    t.any("seeds", 5, "S (seeds 1..S) or a list of distinct seeds");
    t.any("scoring", nullptr, "{\"problem_of\": FILE} or {\"problem\": {id, params}}");
    t.any("test", json::object(), "{scenarios, episodes, traces}");
    t.any("overrides", json::object(), "{train, evolve}: merge patches applied to every config");
    t.any("methods", nullptr, "[{name, label, kind, controller | config, features}, ...]");
    t.any("quick", json::object(), "the --quick profile");
    return t;
  }();
  return s;
}

const schema& test_schema() {
  static const schema s = [] {
    schema t;
    t.any("scenarios", default_scenarios(), "test scenarios: ids or {id, params}");
    t.add(nullable_integer("episodes", 1,
                           "episodes per scenario; null: a fixed scenario's distinct starts, else "
                           "the scoring problem's episodes"));
    t.any("traces", default_traces(), "scenario ids whose first episode is traced (first seed)");
    return t;
  }();
  return s;
}

const schema& overrides_schema() {
  static const schema s = [] {
    schema t;
    t.any("train", json::object(), "merge patch applied to every training config");
    t.any("evolve", json::object(), "merge patch applied to every evolution config");
    return t;
  }();
  return s;
}

const schema& quick_schema() {
  static const schema s = [] {
    schema t;
    t.any("train", json::object(), "merge patch applied to every training config");
    t.any("evolve", json::object(), "merge patch applied to every evolution config");
    t.add(nullable_integer("node_training_steps", 1,
                           "steps of every inline training config (trained controllers)"));
    t.any("scoring", json::object(), "merge patch applied to the scoring problem");
    t.add(nullable_integer("test_episodes", 1, "episodes per test scenario"));
    return t;
  }();
  return s;
}

std::string kind_name(method_kind k) {
  switch (k) {
    case method_kind::controller:
      return "controller";
    case method_kind::train:
      return "train";
    case method_kind::evolve:
      return "evolve";
  }
  return "?";
}

bool valid_name(const std::string& n) {
  if (n.empty() || n == "." || n == "..") return false;
  for (const char c : n) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

// Errors raised while reading another file name that file, not the compare config.
json read_method_file(const fs::path& file, const std::string& field) {
  if (!fs::exists(file)) throw input_error(field, "no such file '" + file.string() + "'");
  json j = read_json_file(file);
  if (!j.is_object()) throw input_error(file.string(), "a config must be a JSON object");
  return j;
}

std::vector<std::uint64_t> parse_seeds(const json& j) {
  std::vector<std::uint64_t> out;
  if (j.is_number()) {
    const double v = j.get<double>();
    if (v != std::floor(v) || v < 1 || v > 100000)
      throw input_error("seeds", "a seed count must be an integer in [1, 100000], got " + j.dump());
    for (std::uint64_t s = 1; s <= static_cast<std::uint64_t>(v); ++s)
      out.push_back(s);
    return out;
  }
  if (!j.is_array() || j.empty())
    throw input_error("seeds",
                      "must be a seed count or a non-empty list of seeds, got " + j.dump());
  std::set<std::uint64_t> seen;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& v = j[i];
    if (!v.is_number_integer() || v.get<long long>() < 0)
      throw input_error(join_path("seeds", i), "must be an integer >= 0, got " + v.dump());
    const auto s = v.get<std::uint64_t>();
    if (!seen.insert(s).second)
      throw input_error(join_path("seeds", i), "seed " + std::to_string(s) + " is listed twice");
    out.push_back(s);
  }
  return out;
}

json parse_scoring(const json& j, std::string& source) {
  if (!j.is_object() || j.size() != 1 || !(j.contains("problem_of") || j.contains("problem")))
    throw input_error(
        "scoring",
        "must be {\"problem_of\": FILE} or {\"problem\": {id, params}}, got " + j.dump());
  json problem;
  if (j.contains("problem_of")) {
    if (!j.at("problem_of").is_string())
      throw input_error("scoring.problem_of", "must be a file name");
    source = j.at("problem_of").get<std::string>();
    const json config = read_method_file(source, "scoring.problem_of");
    if (!config.contains("problem"))
      throw input_error("scoring.problem_of", "'" + source + "' has no `problem`");
    problem = config.at("problem");
  } else {
    source = "inline";
    problem = j.at("problem");
  }
  json resolved = problem_registry<evo::gnp_genome>().resolve(problem, "scoring.problem");
  if (resolved.at("id") != "soccer")
    throw input_error("scoring.problem.id",
                      "must be the soccer problem, got " + resolved.at("id").dump());
  return resolved;
}

compare_method parse_method(const json& m, const std::string& path,
                            const std::set<std::string>& taken) {
  if (!m.is_object()) throw input_error(path, "a method must be an object");
  for (const auto& [key, value] : m.items())
    if (key != "name" && key != "label" && key != "kind" && key != "controller" &&
        key != "config" && key != "features")
      throw input_error(join_path(path, key),
                        "unknown key (known: name, label, kind, controller, config, features)");
  compare_method out;
  if (!m.contains("name") || !m.at("name").is_string() ||
      !valid_name(m.at("name").get<std::string>()))
    throw input_error(join_path(path, "name"),
                      "each method needs a name of letters, digits, '.', '_' and '-', got " +
                          (m.contains("name") ? m.at("name").dump() : std::string("nothing")));
  out.name = m.at("name").get<std::string>();
  if (taken.count(out.name) != 0)
    throw input_error(join_path(path, "name"), "'" + out.name + "' names two methods");
  out.label = out.name;
  if (m.contains("label")) {
    if (!m.at("label").is_string()) throw input_error(join_path(path, "label"), "must be text");
    out.label = m.at("label").get<std::string>();
  }
  const std::string kind = m.contains("kind") && m.at("kind").is_string()
                               ? m.at("kind").get<std::string>()
                               : (m.contains("kind") ? m.at("kind").dump() : "");
  if (kind == "controller")
    out.kind = method_kind::controller;
  else if (kind == "train")
    out.kind = method_kind::train;
  else if (kind == "evolve")
    out.kind = method_kind::evolve;
  else
    throw input_error(join_path(path, "kind"),
                      "unknown method kind '" + kind + "' (known: controller, train, evolve)");
  if (out.kind == method_kind::controller) {
    if (m.contains("config"))
      throw input_error(join_path(path, "config"), "a controller method names a `controller`");
    if (!m.contains("controller"))
      throw input_error(join_path(path, "controller"), "is required for kind controller");
    out.controller =
        sim::controller_registry().resolve(m.at("controller"), join_path(path, "controller"));
  } else {
    if (m.contains("controller"))
      throw input_error(join_path(path, "controller"),
                        "a " + kind + " method names a `config` file");
    if (!m.contains("config") || !m.at("config").is_string())
      throw input_error(join_path(path, "config"), "is required: a config file");
    out.config = m.at("config").get<std::string>();
    const json raw = read_method_file(out.config, join_path(path, "config"));
    if (out.kind == method_kind::train) {
      try {
        (void)control::train_config::from_json(raw);
      } catch (const input_error& e) {
        throw input_error(out.config.string() + (e.where().empty() ? "" : ": " + e.where()),
                          e.detail());
      }
    } else {
      // The full check resolves the config, which trains its node models: that waits for the
      // run. What cannot work at all is refused now.
      const std::string file = out.config.string();
      try {
        if (!raw.contains("genome") || parse_plugin_ref(raw.at("genome"), "genome").id != "gnp")
          throw input_error("genome.id", "compare evolves gnp genomes only");
        if (!raw.contains("problem") ||
            parse_plugin_ref(raw.at("problem"), "problem").id != "soccer")
          throw input_error("problem.id", "compare evolves on the soccer problem only");
        if (raw.contains("islands") && !raw.at("islands").is_null())
          throw input_error("islands", "compare runs single-population evolutions");
      } catch (const input_error& e) {
        throw input_error(file + (e.where().empty() ? "" : ": " + e.where()), e.detail());
      }
    }
  }
  out.features = json::object();
  for (const char* k : feature_keys)
    out.features[k] = "";
  if (m.contains("features")) {
    const json& f = m.at("features");
    const std::string fpath = join_path(path, "features");
    if (!f.is_object()) throw input_error(fpath, "must be an object");
    for (const auto& [key, value] : f.items()) {
      if (!out.features.contains(key))
        throw input_error(join_path(fpath, key),
                          "unknown feature (known: multi_behaviour, calibration, online_learning, "
                          "trained_nodes, extra_stage)");
      if (!value.is_string()) throw input_error(join_path(fpath, key), "must be text");
      out.features[key] = value;
    }
  }
  return out;
}

// A JSON merge patch must be an object: anything else would replace the whole config.
json patch_of(const json& block, const char* key, const char* block_name) {
  const json& p = block.at(key);
  if (!p.is_object())
    throw input_error(join_path(block_name, key), "must be a JSON merge patch (an object)");
  return p;
}

void set_node_training_steps(json& j, long long steps) {
  if (j.is_object()) {
    if (j.contains("id") && j.at("id") == "trained" && j.contains("params") &&
        j.at("params").is_object() && j.at("params").contains("train") &&
        j.at("params").at("train").is_object())
      j["params"]["train"]["steps"] = steps;
    for (auto& [key, value] : j.items())
      set_node_training_steps(value, steps);
  } else if (j.is_array()) {
    for (auto& v : j)
      set_node_training_steps(v, steps);
  }
}

long long integer_or(const json& obj, const char* key, long long fallback) {
  if (!obj.is_object() || !obj.contains(key) || !obj.at(key).is_number()) return fallback;
  return obj.at(key).get<long long>();
}

// The generation's make-up must add up to the population, so a smaller population gets the
// same proportions of elites, crossover and mutation offspring.
void scale_makeup(json& config, long long old_size, long long new_size) {
  if (!config.contains("pipeline") || !config.at("pipeline").is_array()) return;
  for (auto& stage : config["pipeline"]) {
    if (!stage.is_object() || stage.value("id", "") != "vary") continue;
    json& p = stage["params"];
    if (!p.is_object()) p = json::object();
    const long long elites = std::min(integer_or(p, "elites", 1), new_size - 1);
    const long long mutation =
        std::min(integer_or(p, "mutation_offspring", 0) * new_size / std::max(old_size, 1LL),
                 new_size - elites);
    p["elites"] = elites;
    p["mutation_offspring"] = mutation;
    if (p.contains("crossover_offspring") && !p.at("crossover_offspring").is_null())
      p["crossover_offspring"] = new_size - elites - mutation;
  }
}

}  // namespace

compare_config compare_config::from_json(const json& j, const std::string& where) {
  try {
    if (!j.is_object()) throw input_error("", "a compare config must be a JSON object");
    const json r = top_schema().resolve(j, "");
    compare_config c;
    c.description = r.at("description").get<std::string>();
    c.seeds = parse_seeds(r.at("seeds"));
    if (r.at("scoring").is_null()) throw input_error("scoring", "is required");
    c.scoring_problem = parse_scoring(r.at("scoring"), c.scoring_source);
    const json t = test_schema().resolve(r.at("test"), "test");
    const json& sc = t.at("scenarios");
    if (!sc.is_array() || sc.empty())
      throw input_error("test.scenarios", "must be a non-empty array");
    std::set<std::string> scenario_ids;
    for (std::size_t i = 0; i < sc.size(); ++i) {
      c.scenarios.push_back(
          sim::scenario_registry().resolve(sc[i], join_path("test.scenarios", i)));
      const auto id = c.scenarios.back().at("id").get<std::string>();
      if (!scenario_ids.insert(id).second || id == "all")
        throw input_error(join_path("test.scenarios", i),
                          "'" + id + "' is listed twice (or is the reserved name \"all\")");
    }
    c.test_episodes = t.at("episodes");
    const json& tr = t.at("traces");
    if (!tr.is_array()) throw input_error("test.traces", "must be an array of scenario ids");
    for (std::size_t i = 0; i < tr.size(); ++i) {
      if (!tr[i].is_string() || scenario_ids.count(tr[i].get<std::string>()) == 0)
        throw input_error(join_path("test.traces", i),
                          tr[i].dump() + " is not one of test.scenarios");
      c.traces.push_back(tr[i].get<std::string>());
    }
    c.overrides = overrides_schema().resolve(r.at("overrides"), "overrides");
    for (const char* k : {"train", "evolve"})
      (void)patch_of(c.overrides, k, "overrides");
    const json& ms = r.at("methods");
    if (!ms.is_array() || ms.empty())
      throw input_error("methods", "must be a non-empty array of methods");
    std::set<std::string> taken;
    for (std::size_t i = 0; i < ms.size(); ++i) {
      c.methods.push_back(parse_method(ms[i], join_path("methods", i), taken));
      taken.insert(c.methods.back().name);
    }
    c.quick = quick_schema().resolve(r.at("quick"), "quick");
    for (const char* k : {"train", "evolve", "scoring"})
      (void)patch_of(c.quick, k, "quick");
    return c;
  } catch (const input_error& e) {
    throw input_error(where + (e.where().empty() ? "" : ": " + e.where()), e.detail());
  }
}

compare_config compare_config::with_quick() const {
  compare_config c = *this;
  c.quick_applied = true;
  json problem = c.scoring_problem;
  problem.merge_patch(patch_of(quick, "scoring", "quick"));
  c.scoring_problem = problem_registry<evo::gnp_genome>().resolve(problem, "quick.scoring");
  if (!quick.at("test_episodes").is_null()) c.test_episodes = quick.at("test_episodes");
  return c;
}

void compare_config::set_seed_count(long long count) {
  if (count < 1 || count > 100000)
    throw input_error("--seeds", "must be in [1, 100000], got " + std::to_string(count));
  seeds.clear();
  for (long long s = 1; s <= count; ++s)
    seeds.push_back(static_cast<std::uint64_t>(s));
}

json apply_quick_evolve(json config, const json& quick) {
  const long long old_size = integer_or(config, "population_size", 100);
  config.merge_patch(patch_of(quick, "evolve", "quick"));
  const long long new_size = integer_or(config, "population_size", 100);
  if (new_size != old_size && new_size >= 2) scale_makeup(config, old_size, new_size);
  if (!quick.at("node_training_steps").is_null())
    set_node_training_steps(config, quick.at("node_training_steps").get<long long>());
  return config;
}

json apply_quick_train(json config, const json& quick) {
  config.merge_patch(patch_of(quick, "train", "quick"));
  return config;
}

const std::vector<compare_metric>& compare_metrics() {
  static const std::vector<compare_metric> m = {
      {"balls_per_minute", "balls reached per minute", "1/min"},
      {"mean_abs_ball_angle_deg", "mean |angle to ball|", "deg"},
      {"mean_time_to_reach_s", "mean time to reach", "s"},
      {"wall_contacts", "wall contacts per episode", ""},
      {"close_to_wall_steps", "close-to-wall steps per episode", "steps"},
      {"mean_speed_mps", "mean speed", "m/s"},
      {"fitness", "combined fitness", ""},
      {"evaluations", "training cost: evaluations", ""},
      {"simulated_steps", "training cost: simulated steps", "steps"},
  };
  return m;
}

namespace {

double number_at(const json& obj, const char* key) {
  if (!obj.is_object() || !obj.contains(key) || !obj.at(key).is_number())
    return std::numeric_limits<double>::quiet_NaN();
  return obj.at(key).get<double>();
}

}  // namespace

std::vector<double> scope_values(const json& scope, const json& cost) {
  const json& m = scope.at("metrics");
  const double time = number_at(m, "time_s");
  const double balls = number_at(m, "balls_reached");
  return {time > 0 ? balls / time * 60.0 : std::numeric_limits<double>::quiet_NaN(),
          number_at(m, "mean_abs_ball_angle_deg"),
          number_at(m, "mean_time_to_reach_s"),
          number_at(m, "wall_contacts"),
          number_at(m, "close_to_wall_steps"),
          number_at(m, "mean_speed_mps"),
          number_at(scope, "fitness"),
          number_at(cost, "evaluations"),
          number_at(cost, "simulated_steps")};
}

namespace {

std::vector<std::string> scope_names(const compare_config& c) {
  std::vector<std::string> out{"all"};
  for (const auto& s : c.scenarios)
    out.push_back(s.at("id").get<std::string>());
  return out;
}

confidence_interval interval_of(const std::vector<seed_result>& seeds, std::size_t scope,
                                std::size_t metric) {
  std::vector<double> v;
  for (const auto& r : seeds)
    v.push_back(r.scopes.at(scope).second.at(metric));
  return mean_confidence_interval(v);
}

}  // namespace

std::string summary_csv(const compare_config& c,
                        const std::vector<std::vector<seed_result>>& results) {
  std::ostringstream os;
  os << "method,kind,scope,seeds";
  for (const auto& m : compare_metrics())
    os << ',' << m.name << "_mean," << m.name << "_ci95";
  os << '\n';
  const auto scopes = scope_names(c);
  for (std::size_t i = 0; i < c.methods.size(); ++i)
    for (std::size_t s = 0; s < scopes.size(); ++s) {
      os << c.methods[i].name << ',' << kind_name(c.methods[i].kind) << ',' << scopes[s] << ','
         << results[i].size();
      for (std::size_t k = 0; k < compare_metrics().size(); ++k) {
        const confidence_interval ci = interval_of(results[i], s, k);
        os << ',' << format_double(ci.mean) << ',' << format_double(ci.half_width);
      }
      os << '\n';
    }
  return os.str();
}

namespace {

// The test's common scoring: the soccer problem's world, episodes and fitness function, on
// every test scenario. The genome space only satisfies the problem's constructor: controllers
// are run through run_controller, which never looks at it.
struct scoring {
  evo::gnp_space space{json::object()};
  std::unique_ptr<problem<evo::gnp_genome>> owner;
  const soccer_problem* soccer = nullptr;
  std::vector<sim::scenario_ptr> scenarios;
  std::vector<std::string> ids;
  std::vector<std::size_t> episodes;

  explicit scoring(const compare_config& c) {
    owner = problem_registry<evo::gnp_genome>().create(c.scoring_problem, "scoring.problem", space);
    soccer = dynamic_cast<const soccer_problem*>(owner.get());
    if (soccer == nullptr) throw input_error("scoring.problem.id", "must be the soccer problem");
    for (const auto& ref : c.scenarios) {
      scenarios.push_back(sim::scenario_registry().create(ref, "test.scenarios", soccer->world()));
      ids.push_back(ref.at("id").get<std::string>());
      const auto distinct = scenarios.back()->distinct_starts();
      episodes.push_back(!c.test_episodes.is_null()
                             ? c.test_episodes.get<std::size_t>()
                             : (distinct > 0 ? distinct : soccer->episodes()));
    }
  }
};

eval_context test_context(std::uint64_t seed) {
  return {seed, 0, 0, tag("compare.test")};
}

json run_test(const scoring& sc, const sim::controller& prototype, std::uint64_t seed,
              int threads) {
  std::vector<soccer_run> runs(sc.scenarios.size());
  parallel_executor executor(threads);
  executor.for_each(runs.size(), [&](std::size_t s) {
    soccer_run_options ro;
    ro.scenario = sc.scenarios[s].get();
    ro.episodes = sc.episodes[s];
    ro.learning = false;
    ro.epsilon = 0.0;
    const sim::controller_ptr c = prototype.clone();
    runs[s] = sc.soccer->run_controller(*c, test_context(seed), ro);
  });
  json scenarios = json::array();
  std::vector<sim::episode_metrics> all;
  double score_sum = 0.0;
  for (std::size_t s = 0; s < runs.size(); ++s) {
    scenarios.push_back({{"scenario", sc.ids[s]},
                         {"episodes", runs[s].episodes.size()},
                         {"fitness", detail::number_or_null(runs[s].result.fitness)},
                         {"metrics", sim::summarize(runs[s].episodes)}});
    all.insert(all.end(), runs[s].episodes.begin(), runs[s].episodes.end());
    for (const auto& score : runs[s].scores)
      score_sum += score.score;
  }
  const double n = static_cast<double>(all.size());
  return {{"scenarios", scenarios},
          {"all",
           {{"scenario", "all"},
            {"episodes", all.size()},
            {"fitness", detail::number_or_null(n > 0 ? score_sum / n : 0.0)},
            {"metrics", sim::summarize(all)}}}};
}

// The first test episode of a scenario, traced: the same start, respawns and controller state
// as in run_test, whose episode seed soccer_problem derives this way.
void write_traces(const scoring& sc, const std::vector<std::string>& which,
                  const sim::controller& prototype, std::uint64_t seed, const fs::path& dir) {
  if (which.empty()) return;
  fs::create_directories(dir);
  const std::uint64_t episode_seed =
      test_context(seed).shared_stream(tag("soccer.episodes")).next();
  sim::episode_runner runner(sc.soccer->world(), sc.soccer->episode());
  for (std::size_t s = 0; s < sc.ids.size(); ++s) {
    if (std::find(which.begin(), which.end(), sc.ids[s]) == which.end()) continue;
    std::ostringstream text;
    {
      sim::trace_writer trace(text, sim::trace_format::csv);
      sim::episode_hooks hooks;
      hooks.trace = &trace;
      const sim::controller_ptr c = prototype.clone();
      runner.run(*sc.scenarios[s], *c, episode_seed, 0, hooks);
      trace.finish();
    }
    write_file_atomic(dir / (sc.ids[s] + ".csv"), text.str());
  }
}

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

struct method_seed {
  const compare_method* method = nullptr;
  std::uint64_t seed = 0;
  bool first_seed = false;
  fs::path dir;
  json inputs;  ///< what makes the result; its hash decides whether it must be redone
  std::string key;
};

json method_config(const compare_config& c, const compare_method& m, std::uint64_t seed) {
  if (m.kind == method_kind::controller) return m.controller;
  json raw = read_method_file(m.config, m.config.string());
  raw["seed"] = seed;
  if (m.kind == method_kind::train) {
    raw.merge_patch(c.overrides.at("train"));
    if (c.quick_applied) raw = apply_quick_train(std::move(raw), c.quick);
  } else {
    raw.erase("after_run");
    raw.merge_patch(c.overrides.at("evolve"));
    if (c.quick_applied) raw = apply_quick_evolve(std::move(raw), c.quick);
  }
  return raw;
}

json read_if_valid(const fs::path& file) {
  if (!fs::exists(file)) return nullptr;
  try {
    return read_json_file(file);
  } catch (const input_error&) {
    return nullptr;
  }
}

bool finished(const method_seed& ms) {
  const json t = read_if_valid(ms.dir / "test.json");
  return t.is_object() && t.value("format", "") == test_format &&
         t.value("inputs_sha256", "") == ms.key && fs::exists(ms.dir / "timing.json");
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

int evolve(const compare_config&, const compare_options& o, const method_seed& ms,
           std::ostream& log) {
  const std::string file = ms.method->config.string();
  const fs::path run_dir = ms.dir / "run";
  control::forget_models();
  control::set_model_cache_directory(o.out / "models");
  control::set_model_log(o.quiet ? nullptr : &log);
  json resolved;
  try {
    resolved = resolve_config(ms.inputs.at("config"));
  } catch (const input_error& e) {
    throw input_error(file + (e.where().empty() ? "" : ": " + e.where()), e.detail());
  }
  std::unique_ptr<experiment> exp;
  try {
    exp = make_experiment(resolved);
  } catch (const input_error& e) {
    throw input_error(file + (e.where().empty() ? "" : ": " + e.where()), e.detail());
  }
  run_request request;
  request.settings.dir = run_dir;
  request.settings.quiet = o.quiet;
  request.threads = o.threads;
  if (fs::exists(run_dir / "config.json")) {
    const std::string hash = config_identity_hash(resolved);
    const auto candidates = list_checkpoints(run_dir / "checkpoints");
    for (auto it = candidates.rbegin(); it != candidates.rend(); ++it) {
      json doc;
      try {
        doc = read_checkpoint_document(it->second, hash);
      } catch (const std::exception&) {
        continue;  // an unreadable newest checkpoint: an older one will do
      }
      control::set_model_cache_directory(run_dir / "models");
      if (!o.quiet) log << "gnp compare: resuming " << run_dir.string() << "\n";
      return exp->resume(doc, request);
    }
    fs::remove_all(run_dir);
  }
  fs::create_directories(run_dir / "checkpoints");
  write_file_atomic(run_dir / "config.json", dump_pretty(resolved));
  control::save_models(run_dir / "models");
  control::set_model_cache_directory(run_dir / "models");
  return exp->run(request);
}

int make_method_seed(const compare_config& c, const compare_options& o, const scoring& sc,
                     const method_seed& ms, std::ostream& log) {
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
      cost = {{"evaluations", 0}, {"simulated_steps", 0}};
      made = {{"controller", m.controller}};
      break;
    case method_kind::train: {
      control::train_config tc;
      try {
        tc = control::train_config::from_json(ms.inputs.at("config"));
      } catch (const input_error& e) {
        throw input_error(m.config.string() + (e.where().empty() ? "" : ": " + e.where()),
                          e.detail());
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
      const int status = evolve(c, o, ms, log);
      if (status != 0) return status;
      controller = run_individual_controller(ms.dir / "run", 1, false);
      cost = evolve_cost(ms.dir / "run");
      made = {{"run", "run"}};
      break;
    }
  }
  json test = run_test(sc, *controller, ms.seed, o.threads);
  if (ms.first_seed) write_traces(sc, c.traces, *controller, ms.seed, ms.dir / "traces");
  const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
  write_file_atomic(ms.dir / "timing.json",
                    dump_pretty({{"seconds", dt.count()},
                                 {"note",
                                  "wall time of the invocation that finished it; not "
                                  "deterministic"}}));
  test["format"] = test_format;
  test["version"] = format_version;
  test["method"] = m.name;
  test["kind"] = kind_name(m.kind);
  test["seed"] = ms.seed;
  test["inputs_sha256"] = ms.key;
  test["cost"] = cost;
  test["made"] = made;
  write_file_atomic(ms.dir / "test.json", dump_pretty(test));
  if (!o.quiet)
    log << "gnp compare: " << m.name << " seed " << ms.seed << ": done in "
        << seconds_text(dt.count()) << ", fitness "
        << format_double(test.at("all").at("fitness").is_number()
                             ? test.at("all").at("fitness").get<double>()
                             : std::numeric_limits<double>::quiet_NaN())
        << "\n";
  return 0;
}

seed_result read_result(const compare_config& c, const method_seed& ms) {
  const json t = read_json_file(ms.dir / "test.json");
  seed_result r;
  r.seed = ms.seed;
  r.scopes.emplace_back("all", scope_values(t.at("all"), t.at("cost")));
  const auto names = scope_names(c);
  for (std::size_t s = 1; s < names.size(); ++s) {
    const json* found = nullptr;
    for (const auto& sc : t.at("scenarios"))
      if (sc.at("scenario") == names[s]) found = &sc;
    if (found == nullptr)
      throw std::runtime_error((ms.dir / "test.json").string() + ": no scenario " + names[s]);
    r.scopes.emplace_back(names[s], scope_values(*found, t.at("cost")));
  }
  r.seconds = number_at(read_json_file(ms.dir / "timing.json"), "seconds");
  return r;
}

json ci_json(const confidence_interval& ci, const std::vector<double>& values) {
  json v = json::array();
  for (const double x : values)
    v.push_back(detail::number_or_null(x));
  return {{"n", ci.n},
          {"mean", detail::number_or_null(ci.mean)},
          {"sd", detail::number_or_null(ci.sd)},
          {"ci95", detail::number_or_null(ci.half_width)},
          {"low", detail::number_or_null(ci.low)},
          {"high", detail::number_or_null(ci.high)},
          {"values", v}};
}

json summary_json(const compare_config& c, const std::vector<std::vector<seed_result>>& results) {
  json metrics = json::array();
  for (const auto& m : compare_metrics())
    metrics.push_back({{"name", m.name}, {"label", m.label}, {"unit", m.unit}});
  json methods = json::array();
  const auto scopes = scope_names(c);
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    const auto& m = c.methods[i];
    json per_scope = json::object();
    for (std::size_t s = 0; s < scopes.size(); ++s) {
      json cells = json::object();
      for (std::size_t k = 0; k < compare_metrics().size(); ++k) {
        std::vector<double> values;
        for (const auto& r : results[i])
          values.push_back(r.scopes.at(s).second.at(k));
        cells[compare_metrics()[k].name] = ci_json(interval_of(results[i], s, k), values);
      }
      per_scope[scopes[s]] = cells;
    }
    methods.push_back(
        {{"name", m.name},
         {"label", m.label},
         {"kind", kind_name(m.kind)},
         {"source", m.kind == method_kind::controller ? m.controller : json(m.config.string())},
         {"features", m.features},
         {"scopes", per_scope}});
  }
  json scenario_refs = json::array();
  for (const auto& s : c.scenarios)
    scenario_refs.push_back(s);
  return {{"format", summary_format},
          {"version", format_version},
          {"description", c.description},
          {"seeds", c.seeds},
          {"quick", c.quick_applied},
          {"scoring", {{"source", c.scoring_source}, {"problem", c.scoring_problem}}},
          {"scenarios", scenario_refs},
          {"scopes", scopes},
          {"metrics", metrics},
          {"methods", methods},
          {"confidence",
           "95% two-sided, Student t with n - 1 degrees of freedom over the seeds; "
           "undefined values (no ball reached) left out"}};
}

std::string timing_csv(const compare_config& c,
                       const std::vector<std::vector<seed_result>>& results) {
  std::ostringstream os;
  os << "method,seeds,seconds_mean,seconds_ci95,seconds_total\n";
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    std::vector<double> v;
    double total = 0.0;
    for (const auto& r : results[i]) {
      v.push_back(r.seconds);
      total += r.seconds;
    }
    const confidence_interval ci = mean_confidence_interval(v);
    os << c.methods[i].name << ',' << results[i].size() << ',' << format_double(ci.mean) << ','
       << format_double(ci.half_width) << ',' << format_double(total) << '\n';
  }
  return os.str();
}

// Three significant digits for the mean, the half-width to the same decimal place.
std::string cell(const confidence_interval& ci, bool integer = false) {
  if (std::isnan(ci.mean)) return "-";
  char buf[96];
  if (integer) {
    if (std::isnan(ci.half_width) || ci.half_width == 0.0)
      std::snprintf(buf, sizeof buf, "%.0f", ci.mean);
    else
      std::snprintf(buf, sizeof buf, "%.0f ± %.0f", ci.mean, ci.half_width);
    return buf;
  }
  const double mag = std::abs(ci.mean) > 0 ? std::floor(std::log10(std::abs(ci.mean))) : 0.0;
  const int decimals = static_cast<int>(std::max(0.0, std::min(6.0, 2.0 - mag)));
  if (std::isnan(ci.half_width))
    std::snprintf(buf, sizeof buf, "%.*f", decimals, ci.mean);
  else
    std::snprintf(buf, sizeof buf, "%.*f ± %.*f", decimals, ci.mean, decimals, ci.half_width);
  return buf;
}

std::string md_escape(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    if (ch == '|') out += "\\";
    out += ch;
  }
  return out;
}

std::string fitness_id(const json& problem) {
  const json& f = problem.at("params").at("fitness");
  if (f.is_string()) return f.get<std::string>();
  return f.is_object() && f.contains("id") && f.at("id").is_string() ? f.at("id").get<std::string>()
                                                                     : f.dump();
}

std::string readme(const compare_config& c, const compare_options& o,
                   const std::vector<std::vector<seed_result>>& results) {
  std::ostringstream os;
  const auto scopes = scope_names(c);
  const auto& metrics = compare_metrics();
  std::string seeds;
  for (const auto s : c.seeds)
    seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
  const scoring sc(c);
  os << "# Method comparison\n\n";
  if (!c.description.empty()) os << c.description << "\n\n";
  os << "Made by `" << o.command << "`: seeds " << seeds
     << (c.quick_applied ? ", **quick profile** (shrunk budgets: a smoke test, not a result)" : "")
     << ".\n\n";
  os << "Every method is tested on the same starts for the same seed: ";
  for (std::size_t s = 0; s < sc.ids.size(); ++s)
    os << (s ? ", " : "") << "`" << sc.ids[s] << "` (" << sc.episodes[s] << " episodes)";
  os << ", episodes of " << sc.soccer->episode().steps << " steps ("
     << format_double(static_cast<double>(sc.soccer->episode().steps) / 60.0)
     << " s), scored by the fitness function `" << fitness_id(c.scoring_problem)
     << "` (parameters in `summary.json`) of the `problem` of "
     << (c.scoring_source == "inline" ? std::string("the compare config")
                                      : "`" + c.scoring_source + "`")
     << " (the \"combined fitness\" column). Evolved methods are tested with the fittest "
        "individual of their last generation, learning off and greedy sub-node choice; trained "
        "methods with their greedy model.\n\n";
  os << "Each cell: mean ± half-width of the 95% confidence interval over the seeds (Student t, "
        "n - 1 degrees of freedom); per-seed values in `summary.json`.\n\n";

  auto table = [&](std::size_t scope, const std::vector<std::size_t>& cols) {
    os << "| method |";
    for (const auto k : cols)
      os << ' ' << md_escape(metrics[k].label)
         << (metrics[k].unit[0] ? std::string(" (") + metrics[k].unit + ")" : "") << " |";
    os << "\n|---|";
    for (std::size_t k = 0; k < cols.size(); ++k)
      os << "---|";
    os << '\n';
    for (std::size_t i = 0; i < c.methods.size(); ++i) {
      os << "| " << md_escape(c.methods[i].label) << " |";
      for (const auto k : cols)
        os << ' ' << cell(interval_of(results[i], scope, k), k >= 7) << " |";
      os << '\n';
    }
    os << '\n';
  };
  os << "## All test scenarios together\n\n";
  table(0, {0, 1, 2, 3, 4, 5, 6});
  os << "## Combined fitness per scenario\n\n| method |";
  for (std::size_t s = 1; s < scopes.size(); ++s)
    os << " `" << scopes[s] << "` |";
  os << "\n|---|";
  for (std::size_t s = 1; s < scopes.size(); ++s)
    os << "---|";
  os << '\n';
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    os << "| " << md_escape(c.methods[i].label) << " |";
    for (std::size_t s = 1; s < scopes.size(); ++s)
      os << ' ' << cell(interval_of(results[i], s, 6)) << " |";
    os << '\n';
  }
  os << "\n## Wall contacts / close-to-wall steps per episode, per scenario\n\n| method |";
  for (std::size_t s = 1; s < scopes.size(); ++s)
    os << " `" << scopes[s] << "` |";
  os << "\n|---|";
  for (std::size_t s = 1; s < scopes.size(); ++s)
    os << "---|";
  os << '\n';
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    os << "| " << md_escape(c.methods[i].label) << " |";
    for (std::size_t s = 1; s < scopes.size(); ++s)
      os << ' ' << cell(interval_of(results[i], s, 3)) << " / "
         << cell(interval_of(results[i], s, 4)) << " |";
    os << '\n';
  }
  os << "\n## Training cost\n\n"
        "Evaluations: individuals evaluated by evolution (hill-climbing included). Simulated "
        "steps: control steps spent making the controller (training steps, or evaluations x "
        "episodes x steps plus the steps that trained the evolved graph's node models, which "
        "every seed shares). Seconds: wall time on the machine that made the report, the only "
        "non-deterministic column (`timing.csv`; a seed that found the node models already "
        "trained did not pay for them).\n\n"
        "| method | evaluations | simulated steps | seconds |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    std::vector<double> secs;
    for (const auto& r : results[i])
      secs.push_back(r.seconds);
    os << "| " << md_escape(c.methods[i].label) << " | "
       << cell(interval_of(results[i], 0, 7), true) << " | "
       << cell(interval_of(results[i], 0, 8), true) << " | " << cell(mean_confidence_interval(secs))
       << " |\n";
  }
  os << "\n## Features\n\n"
        "| method | kind | multi-behaviour | what must be calibrated | online learning | "
        "integration of trained nodes | extra learning stage |\n|---|---|---|---|---|---|---|\n";
  for (const auto& m : c.methods) {
    os << "| " << md_escape(m.label) << " | " << kind_name(m.kind);
    for (const char* k : feature_keys)
      os << " | " << md_escape(m.features.value(k, ""));
    os << " |\n";
  }
  os << "\n## Figures\n\n"
        "Drawn from this folder by `python3 tools/plot_report.py "
     << o.out.string()
     << "` (PNG and SVG in `figures/`):\n\n"
        "- `figures/learning_angle_50.png`, `figures/learning_angle_500.png`: mean |angle to "
        "ball| per 50 and per 500 training steps, mean and 95% band over the seeds (trained "
        "methods)\n"
        "- `figures/learning_close_wall_500.png`: close-to-wall steps per 500 training steps\n"
        "- `figures/evolution_best.png`: best fitness per generation, mean and band (evolved "
        "methods)\n"
        "- `figures/hill_climbing_top3.png`: mean fitness of the three fittest per generation, "
        "with and without hill-climbing\n"
        "- `figures/traces.png`: robot and ball paths on the field, first seed, first episode "
        "of each traced scenario\n"
        "- `figures/graph-<method>.png`: the best GNP graph of the first seed (Graphviz)\n\n";
  os << "## Files\n\n"
        "- `summary.csv`, `summary.json`: the tables above with every scope and the per-seed "
        "values (deterministic: the same config and seeds give the same bytes)\n"
        "- `timing.csv`: seconds per method\n"
        "- `methods/<method>/seed-<s>/`: `test.json`, `inputs.json`, `timing.json`, `run/` "
        "(evolved: the run directory), `model.json` and `curve.csv` (trained), `traces/`\n";
  return os.str();
}

}  // namespace

int run_compare(const compare_config& c, const compare_options& o, std::ostream& log) {
  std::error_code ec;
  fs::create_directories(o.out / "methods", ec);
  if (ec) throw input_error("--out", "cannot create " + o.out.string() + ": " + ec.message());
  const scoring sc(c);
  std::vector<std::vector<method_seed>> plan(c.methods.size());
  for (std::size_t i = 0; i < c.methods.size(); ++i)
    for (std::size_t j = 0; j < c.seeds.size(); ++j) {
      method_seed ms;
      ms.method = &c.methods[i];
      ms.seed = c.seeds[j];
      ms.first_seed = j == 0;
      ms.dir = o.out / "methods" / c.methods[i].name / ("seed-" + std::to_string(c.seeds[j]));
      ms.inputs = {{"kind", kind_name(c.methods[i].kind)},
                   {"config", method_config(c, c.methods[i], c.seeds[j])},
                   {"seed", c.seeds[j]},
                   {"scoring", c.scoring_problem},
                   {"scenarios", c.scenarios},
                   {"test_episodes", c.test_episodes},
                   {"traces", ms.first_seed ? json(c.traces) : json::array()}};
      ms.key = sha256_hex(ms.inputs.dump());
      plan[i].push_back(std::move(ms));
    }
  const std::size_t total = c.methods.size() * c.seeds.size();
  std::size_t done = 0;
  for (const auto& seeds : plan)
    for (const auto& ms : seeds) {
      ++done;
      const std::string what = "[" + std::to_string(done) + "/" + std::to_string(total) + "] " +
                               ms.method->name + " seed " + std::to_string(ms.seed);
      if (finished(ms)) {
        if (!o.quiet) log << "gnp compare: " << what << ": done before, kept\n";
        continue;
      }
      if (stop_signal() != 0) return 128 + stop_signal();
      if (!o.quiet) log << "gnp compare: " << what << ": " << kind_name(ms.method->kind) << "\n";
      const int status = make_method_seed(c, o, sc, ms, log);
      if (status != 0) {
        log << "gnp compare: stopped; run the same command again to continue\n";
        return status;
      }
    }
  std::vector<std::vector<seed_result>> results(c.methods.size());
  for (std::size_t i = 0; i < plan.size(); ++i)
    for (const auto& ms : plan[i])
      results[i].push_back(read_result(c, ms));
  write_file_atomic(o.out / "summary.csv", summary_csv(c, results));
  write_file_atomic(o.out / "summary.json", dump_pretty(summary_json(c, results)));
  write_file_atomic(o.out / "timing.csv", timing_csv(c, results));
  write_file_atomic(o.out / "README.md", readme(c, o, results));
  return 0;
}

}  // namespace gnp::fitness

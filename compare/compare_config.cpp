#include "compare/compare_config.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "control/trainer.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/problem.hpp"
#include "core/registry.hpp"
#include "core/schema.hpp"
#include "evo/gnp_space.hpp"
#include "sim/controller.hpp"
#include "sim/scenario.hpp"

namespace gnp::compare {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

param_spec nullable(const char* name, param_type type, double min, const char* doc) {
  return {name, type, nullptr, min, std::nullopt, {}, doc, false, true};
}

// A typed parameter with a default (the type is checked, the value by whoever uses it).
param_spec typed(const char* name, param_type type, json def, const char* doc) {
  return {name, type, std::move(def), std::nullopt, std::nullopt, {}, doc, false, false};
}

param_spec required(const char* name, param_type type, std::vector<std::string> choices,
                    const char* doc) {
  return {name, type, nullptr, std::nullopt, std::nullopt, std::move(choices), doc, true, false};
}

const schema& top_schema() {
  static const schema s = [] {
    schema t;
    t.string("description", "", {}, "free text");
    t.any("seeds", 10, "S (seeds 1..S) or a list of distinct seeds");
    t.add(required("scoring", param_type::object, {},
                   "{\"problem_of\": FILE} or {\"problem\": {id, params}}"));
    t.add(typed("test", param_type::object, json::object(), "{scenarios, episodes, traces}"));
    t.add(typed("overrides", param_type::object, json::object(),
                "{train, evolve}: merge patches applied to every config"));
    t.add(required("methods", param_type::array, {},
                   "[{name, label, kind, controller | config, features}, ...]"));
    t.string("reference", "", {}, "the method every other one is tested against");
    t.add(typed("pairs", param_type::array, json::array(),
                "[[a, b], ...]: further pairs of methods tested against each other"));
    t.add(typed("quick", param_type::object, json::object(), "the --quick profile"));
    return t;
  }();
  return s;
}

const schema& scoring_schema() {
  static const schema s = [] {
    schema t;
    t.add(nullable("problem_of", param_type::string, 0, "an evolution config file"));
    t.any("problem", nullptr, "a soccer problem: {id, params}");
    return t;
  }();
  return s;
}

const schema& test_schema() {
  static const schema s = [] {
    schema t;
    t.add(typed("scenarios", param_type::array,
                json{"test-set", "close-to-wall-1", "close-to-wall-2", "close-to-wall-3",
                     "close-to-wall-4"},
                "test scenarios: ids or {id, params}"));
    t.add(nullable("episodes", param_type::integer, 1,
                   "episodes per scenario; null: a fixed scenario's distinct starts, else the "
                   "scoring problem's episodes"));
    t.add(typed("traces", param_type::array,
                json{"close-to-wall-1", "close-to-wall-2", "close-to-wall-3", "close-to-wall-4"},
                "scenario ids whose first episode is traced"));
    return t;
  }();
  return s;
}

param_spec patch(const char* name, const char* doc) {
  return typed(name, param_type::object, json::object(), doc);
}

const schema& overrides_schema() {
  static const schema s = [] {
    schema t;
    t.add(patch("train", "merge patch applied to every training config"));
    t.add(patch("evolve", "merge patch applied to every evolution config"));
    return t;
  }();
  return s;
}

const schema& quick_schema() {
  static const schema s = [] {
    schema t;
    t.add(patch("train", "merge patch applied to every training config"));
    t.add(patch("evolve", "merge patch applied to every evolution config"));
    t.add(patch("node_training", "merge patch applied to every trained node's training config"));
    t.add(patch("scoring", "merge patch applied to the scoring problem"));
    t.add(nullable("test_episodes", param_type::integer, 1, "episodes per test scenario"));
    return t;
  }();
  return s;
}

const schema& method_schema() {
  static const schema s = [] {
    schema t;
    t.add(required("name", param_type::string, {}, "folder name under methods/"));
    t.string("label", "", {}, "for tables (default: the name)");
    t.add(required("kind", param_type::string, {"controller", "train", "evolve"},
                   "controller, train or evolve"));
    t.any("controller", nullptr, "kind controller: a registered controller, id or {id, params}");
    t.add(nullable("config", param_type::string, 0, "kind train or evolve: the config file"));
    t.add(typed("features", param_type::object, json::object(), "texts of the feature table"));
    return t;
  }();
  return s;
}

const schema& features_schema() {
  static const schema s = [] {
    schema t;
    t.string("multi_behaviour", "", {}, "does one controller pursue and avoid walls");
    t.string("calibration", "", {}, "what must be calibrated by hand");
    t.string("online_learning", "", {}, "learning while it runs");
    t.string("trained_nodes", "", {}, "how trained controllers are integrated");
    t.string("extra_stage", "", {}, "stages beyond the method's own learning");
    return t;
  }();
  return s;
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

json parse_scoring(const json& given, std::string& source) {
  const json j = scoring_schema().resolve(given, "scoring");
  if (j.at("problem_of").is_null() == j.at("problem").is_null())
    throw input_error("scoring", "give one of problem_of (a config file) and problem");
  json problem;
  if (!j.at("problem_of").is_null()) {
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

// An evolution config's full check resolves it, which trains its node models: that waits for
// the run. What cannot work at all is refused now.
void check_evolution_config(const json& raw) {
  if (!raw.contains("genome") || parse_plugin_ref(raw.at("genome"), "genome").id != "gnp")
    throw input_error("genome.id", "compare evolves gnp genomes only");
  if (!raw.contains("problem") || parse_plugin_ref(raw.at("problem"), "problem").id != "soccer")
    throw input_error("problem.id", "compare evolves on the soccer problem only");
  if (raw.contains("islands") && !raw.at("islands").is_null())
    throw input_error("islands", "compare runs single-population evolutions");
}

compare_method parse_method(const json& given, const std::string& path,
                            const std::set<std::string>& taken) {
  const json m = method_schema().resolve(given, path);
  compare_method out;
  out.name = m.at("name").get<std::string>();
  if (!valid_name(out.name))
    throw input_error(join_path(path, "name"),
                      "must be letters, digits, '.', '_' and '-', got \"" + out.name + "\"");
  if (taken.count(out.name) != 0)
    throw input_error(join_path(path, "name"), "'" + out.name + "' names two methods");
  out.label =
      m.at("label").get<std::string>().empty() ? out.name : m.at("label").get<std::string>();
  const std::string kind = m.at("kind").get<std::string>();
  out.kind = kind == "controller" ? method_kind::controller
             : kind == "train"    ? method_kind::train
                                  : method_kind::evolve;
  if (out.kind == method_kind::controller) {
    if (!m.at("config").is_null())
      throw input_error(join_path(path, "config"), "a controller method names a `controller`");
    if (m.at("controller").is_null())
      throw input_error(join_path(path, "controller"), "is required for kind controller");
    out.controller =
        sim::controller_registry().resolve(m.at("controller"), join_path(path, "controller"));
  } else {
    if (!m.at("controller").is_null())
      throw input_error(join_path(path, "controller"),
                        "a " + kind + " method names a `config` file");
    if (m.at("config").is_null())
      throw input_error(join_path(path, "config"), "is required: a config file");
    out.config = m.at("config").get<std::string>();
    const json raw = read_method_file(out.config, join_path(path, "config"));
    try {
      if (out.kind == method_kind::train)
        (void)control::train_config::from_json(raw);
      else
        check_evolution_config(raw);
    } catch (const input_error& e) {
      throw e.in_file(out.config.string());
    }
  }
  out.features = features_schema().resolve(m.at("features"), join_path(path, "features"));
  return out;
}

}  // namespace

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

const std::vector<std::string>& feature_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& p : features_schema().params())
      k.push_back(p.name);
    return k;
  }();
  return keys;
}

compare_config compare_config::from_json(const json& j, const std::string& where) {
  try {
    if (!j.is_object()) throw input_error("", "a compare config must be a JSON object");
    const json r = top_schema().resolve(j, "");
    compare_config c;
    c.description = r.at("description").get<std::string>();
    c.seeds = parse_seeds(r.at("seeds"));
    c.scoring_problem = parse_scoring(r.at("scoring"), c.scoring_source);
    const json t = test_schema().resolve(r.at("test"), "test");
    const json& sc = t.at("scenarios");
    if (sc.empty()) throw input_error("test.scenarios", "must be a non-empty array");
    std::set<std::string> scenario_ids;
    for (std::size_t i = 0; i < sc.size(); ++i) {
      c.scenarios.push_back(
          sim::scenario_registry().resolve(sc[i], join_path("test.scenarios", i)));
      const auto id = c.scenarios.back().at("id").get<std::string>();
      if (!scenario_ids.insert(id).second || id == "all")
        throw input_error(join_path("test.scenarios", i),
                          "'" + id + "' is listed twice (or is the reserved name \"all\")");
    }
    if (!t.at("episodes").is_null()) c.test_episodes = t.at("episodes").get<std::size_t>();
    const json& tr = t.at("traces");
    for (std::size_t i = 0; i < tr.size(); ++i) {
      if (!tr[i].is_string() || scenario_ids.count(tr[i].get<std::string>()) == 0)
        throw input_error(join_path("test.traces", i),
                          tr[i].dump() + " is not one of test.scenarios");
      c.traces.push_back(tr[i].get<std::string>());
    }
    c.overrides = overrides_schema().resolve(r.at("overrides"), "overrides");
    const json& ms = r.at("methods");
    if (ms.empty()) throw input_error("methods", "must be a non-empty array of methods");
    std::set<std::string> taken;
    for (std::size_t i = 0; i < ms.size(); ++i) {
      c.methods.push_back(parse_method(ms[i], join_path("methods", i), taken));
      taken.insert(c.methods.back().name);
    }
    c.reference = r.at("reference").get<std::string>();
    if (!c.reference.empty() && taken.count(c.reference) == 0)
      throw input_error("reference", "'" + c.reference + "' is not one of the methods");
    const json& pairs = r.at("pairs");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const json& p = pairs[i];
      const std::string path = join_path("pairs", i);
      if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
        throw input_error(path, "must be a pair of method names, got " + p.dump());
      for (std::size_t k = 0; k < 2; ++k)
        if (taken.count(p[k].get<std::string>()) == 0)
          throw input_error(join_path(path, k), p[k].dump() + " is not one of the methods");
      if (p[0] == p[1]) throw input_error(path, "pairs a method with itself");
      c.pairs.emplace_back(p[0].get<std::string>(), p[1].get<std::string>());
    }
    c.quick = quick_schema().resolve(r.at("quick"), "quick");
    return c;
  } catch (const input_error& e) {
    throw e.in_file(where);
  }
}

compare_config compare_config::with_quick() const {
  compare_config c = *this;
  c.quick_applied = true;
  json problem = c.scoring_problem;
  problem.merge_patch(quick.at("scoring"));
  c.scoring_problem = problem_registry<evo::gnp_genome>().resolve(problem, "quick.scoring");
  if (!quick.at("test_episodes").is_null())
    c.test_episodes = quick.at("test_episodes").get<std::size_t>();
  return c;
}

void compare_config::set_seed_count(long long count) {
  if (count < 1 || count > 100000)
    throw input_error("--seeds", "must be in [1, 100000], got " + std::to_string(count));
  seeds.clear();
  for (long long s = 1; s <= count; ++s)
    seeds.push_back(static_cast<std::uint64_t>(s));
}

std::size_t compare_config::method_index(const std::string& name) const {
  for (std::size_t i = 0; i < methods.size(); ++i)
    if (methods[i].name == name) return i;
  throw std::out_of_range("no method '" + name + "'");
}

}  // namespace gnp::compare

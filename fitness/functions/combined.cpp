#include "fitness/functions/combined.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "control/shipped_systems.hpp"
#include "core/error.hpp"

namespace gnp::fitness {

combined::combined(std::vector<combined_part> parts) : m_parts(std::move(parts)) {
  if (m_parts.empty()) throw input_error("parts", "must have at least one part");
}

combined::combined(std::vector<combined_part> parts, combined_fuzzy fuzzy)
    : combined(std::move(parts)) {
  m_fuzzy = true;
  m_combination = std::move(fuzzy);
  m_state = m_combination.engine->make_state();
}

std::vector<std::string> combined::objective_names() const {
  std::vector<std::string> names;
  for (const auto& p : m_parts)
    names.push_back(p.name);
  for (const auto& p : m_parts)
    for (const auto& o : p.fitness->objective_names())
      names.push_back(p.name + "." + o);
  return names;
}

void combined::begin() {
  for (auto& p : m_parts)
    p.fitness->begin();
  if (m_fuzzy) m_state.restart();
}

void combined::observe(const sim::observation& before, const sim::command& cmd,
                       const sim::observation& after) noexcept {
  for (auto& p : m_parts)
    p.fitness->observe(before, cmd, after);
}

episode_score combined::finish() {
  episode_score out;
  std::vector<episode_score> scores;
  scores.reserve(m_parts.size());
  for (auto& p : m_parts) {
    scores.push_back(p.fitness->finish());
    out.objectives.push_back(scores.back().score);
  }
  if (m_fuzzy) {
    const fuzzy::compiled_engine& e = *m_combination.engine;
    std::vector<double> in(e.input_count()), res(e.output_count());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const std::size_t k = m_combination.part_of_input[i];
      in[i] = m_parts[k].weight * scores[k].score;
    }
    e.process(m_state, in.data(), res.data());
    const double y = res[m_combination.output];
    out.score = std::isfinite(y) ? y : 0.0;
  } else {
    for (std::size_t k = 0; k < m_parts.size(); ++k)
      out.score += m_parts[k].weight * scores[k].score;
  }
  for (auto& s : scores)
    out.objectives.insert(out.objectives.end(), s.objectives.begin(), s.objectives.end());
  return out;
}

fitness_function_ptr combined::clone() const {
  std::vector<combined_part> parts;
  parts.reserve(m_parts.size());
  for (const auto& p : m_parts)
    parts.push_back({p.name, p.weight, p.fitness->clone()});
  if (m_fuzzy) return std::make_unique<combined>(std::move(parts), m_combination);
  return std::make_unique<combined>(std::move(parts));
}

namespace {

nlohmann::json default_parts() {
  return nlohmann::json::array({
      {{"fitness", "ball-pursuit-fuzzy"}, {"weight", 1.0}, {"name", "pursuit"}},
      {{"fitness", "wall-avoidance"}, {"weight", 1.0}, {"name", "walls"}},
      {{"fitness", "speed-control"}, {"weight", 0.5}, {"name", "speed"}},
  });
}

const schema& part_schema() {
  static const schema s = [] {
    schema t;
    t.add({"fitness",
           param_type::any,
           nullptr,
           std::nullopt,
           std::nullopt,
           {},
           "the part's fitness function: an id or {id, params}",
           true,
           false});
    t.number("weight", 1.0, std::nullopt, std::nullopt, "weight of the part's score");
    t.string("name", "", {},
             "objective name of the part's score; empty: the fitness id with '_' for '-'");
    return t;
  }();
  return s;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
  for (const char c : s) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

// Resolves every part (its nested fitness function included) and fills in default names, so a
// resolved config names everything; checks the fuzzy system against the parts.
nlohmann::json refine(nlohmann::json p, const std::string& path) {
  const std::string parts_path = join_path(path, "parts");
  const nlohmann::json& given = p.at("parts");
  if (!given.is_array() || given.empty())
    throw input_error(parts_path,
                      "must be a non-empty array of {fitness, weight, name}, got " + given.dump());
  nlohmann::json parts = nlohmann::json::array();
  std::set<std::string> names;
  for (std::size_t i = 0; i < given.size(); ++i) {
    const std::string at = join_path(parts_path, i);
    nlohmann::json part = part_schema().resolve(given[i], at);
    part["fitness"] =
        fitness_function_registry().resolve(part.at("fitness"), join_path(at, "fitness"));
    if (part.at("name").get<std::string>().empty()) {
      // Part names are FLL variables of a fuzzy combination, so identifiers: the id's words
      // joined by '_' (`wall-avoidance` names its part `wall_avoidance`).
      std::string id = part["fitness"].at("id").get<std::string>();
      std::replace(id.begin(), id.end(), '-', '_');
      part["name"] = id;
    }
    const std::string name = part.at("name").get<std::string>();
    if (!is_identifier(name))
      throw input_error(
          join_path(at, "name"),
          "must be letters, digits and '_', not starting with a digit, got '" + name + "'");
    if (!names.insert(name).second)
      throw input_error(join_path(at, "name"), "duplicate part name '" + name + "'");
    parts.push_back(std::move(part));
  }
  p["parts"] = std::move(parts);
  return p;
}

combined_fuzzy fuzzy_combination(const nlohmann::json& p) {
  const std::string file = p.at("file").get<std::string>();
  combined_fuzzy c;
  try {
    c.engine = std::make_shared<const fuzzy::compiled_engine>(control::load_fuzzy_system(file));
  } catch (const input_error& e) {
    throw input_error("file", e.what());
  }
  const fuzzy::system& sys = c.engine->definition();
  const nlohmann::json& parts = p.at("parts");
  std::string inputs;
  for (const auto& v : sys.inputs)
    inputs += (inputs.empty() ? "" : ", ") + v.name;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string name = parts[k].at("name").get<std::string>();
    if (!sys.find_input(name))
      throw input_error(join_path(join_path("parts", k), "name"),
                        "no input variable '" + name + "' in " + file + "; its inputs: " + inputs);
  }
  for (const auto& v : sys.inputs) {
    std::size_t k = 0;
    while (k < parts.size() && parts[k].at("name").get<std::string>() != v.name)
      ++k;
    if (k == parts.size())
      throw input_error("parts",
                        "input variable '" + v.name + "' of " + file + " has no part of that name");
    c.part_of_input.push_back(k);
  }
  const std::string output = p.at("output").get<std::string>();
  const auto o = sys.find_output(output);
  if (!o) {
    std::string outputs;
    for (const auto& v : sys.outputs)
      outputs += (outputs.empty() ? "" : ", ") + v.name;
    throw input_error(
        "output", "no output variable '" + output + "' in " + file + "; its outputs: " + outputs);
  }
  c.output = *o;
  return c;
}

fitness_function_ptr make_combined(const nlohmann::json& p) {
  std::vector<combined_part> parts;
  const nlohmann::json& given = p.at("parts");
  for (std::size_t k = 0; k < given.size(); ++k)
    parts.push_back({given[k].at("name").get<std::string>(), given[k].at("weight").get<double>(),
                     fitness_function_registry().create(
                         given[k].at("fitness"), join_path(join_path("parts", k), "fitness"))});
  if (p.at("mode").get<std::string>() == "fuzzy")
    return std::make_unique<combined>(std::move(parts), fuzzy_combination(p));
  return std::make_unique<combined>(std::move(parts));
}

[[maybe_unused]] const bool combined_registered = [] {
  fitness_function_registry().add(
      {"combined",
       "weighted sum (or fuzzy combination) of named fitness functions; default: pursuit, wall "
       "avoidance and speed",
       schema()
           .string("mode", "weighted", {"weighted", "fuzzy"},
                   "weighted: sum of weight * part score; fuzzy: the parts' weighted scores are "
                   "the inputs of the fuzzy system in `file`")
           .any("parts", default_parts(), "array of {fitness: id or {id, params}, weight, name}")
           .string("file", "configs/fuzzy/fitness_combined.fll", {},
                   "fuzzy mode: the system combining the parts (inputs named after them)")
           .string("output", "score", {}, "fuzzy mode: the output variable giving the score"),
       make_combined, [](nlohmann::json p, const std::string& path) {
         p = refine(std::move(p), path);
         if (p.at("mode").get<std::string>() == "fuzzy") try {
             fuzzy_combination(p);
           } catch (const input_error& e) {
             throw e.nested(path);
           }
         return p;
       }});
  return true;
}();

}  // namespace

}  // namespace gnp::fitness

#include "fitness/functions/fuzzy_rules.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/shipped_systems.hpp"
#include "core/error.hpp"
#include "fitness/functions/ball_pursuit_fuzzy.hpp"

namespace gnp::fitness {

namespace {

std::shared_ptr<const fuzzy::compiled_engine> load(const std::string& file) {
  try {
    return std::make_shared<const fuzzy::compiled_engine>(control::load_fuzzy_system(file));
  } catch (const input_error& e) {
    // The loader names the file and line; the field comes first so the config can be fixed.
    throw input_error("file", e.what());
  }
}

template <class Variables>
std::string names_of(const Variables& vars) {
  std::string out;
  for (const auto& v : vars)
    out += (out.empty() ? "" : ", ") + v.name;
  return out;
}

}  // namespace

schema fuzzy_rules_schema(const fuzzy_rules_options& d) {
  nlohmann::json inputs = nlohmann::json::object();
  for (const auto& [variable, feature] : d.inputs)
    inputs[variable] = feature;
  schema s;
  s.string("file", d.file, {}, "fuzzy system (FLL or JSON); shipped configs/fuzzy paths built in");
  s.any("inputs", inputs,
        "object: FLL input variable -> per-step feature (" + known_step_features() + ")");
  s.string("output", d.output, {}, "output variable giving the per-step score");
  s.number("reach_bonus", d.reach_bonus, 0.0, std::nullopt, "added per ball reached");
  s.number("close_m", d.close_m, 1e-9, std::nullopt,
           "close_to_wall feature: robot body closer than this to a wall, m");
  return s;
}

fuzzy_rules_options fuzzy_rules_options_from_json(const nlohmann::json& p) {
  fuzzy_rules_options o;
  o.file = p.at("file").get<std::string>();
  const nlohmann::json& inputs = p.at("inputs");
  if (!inputs.is_object())
    throw input_error("inputs",
                      "must be an object of input variable -> feature name, got " + inputs.dump());
  for (const auto& [variable, feature] : inputs.items()) {
    if (!feature.is_string())
      throw input_error(join_path("inputs", variable),
                        "must be a feature name (string), got " + feature.dump());
    o.inputs[variable] = feature.get<std::string>();
  }
  o.output = p.at("output").get<std::string>();
  o.reach_bonus = p.at("reach_bonus").get<double>();
  o.close_m = p.at("close_m").get<double>();
  return o;
}

fuzzy_rules::fuzzy_rules(const fuzzy_rules_options& o)
    : m_reach_bonus(o.reach_bonus), m_close_m(o.close_m) {
  // Feature names first: a typo there is the likelier mistake and needs no file to report.
  std::map<std::string, step_feature> mapped;
  for (const auto& [variable, name] : o.inputs) {
    const auto f = find_step_feature(name);
    if (!f)
      throw input_error(join_path("inputs", variable),
                        "unknown feature '" + name + "'; known: " + known_step_features());
    mapped.emplace(variable, *f);
  }
  m_engine = load(o.file);
  const fuzzy::system& sys = m_engine->definition();
  sim::observation jump;
  jump.events.ball_reached = true;
  for (const auto& [variable, f] : mapped)
    if (!sys.find_input(variable))
      throw input_error(join_path("inputs", variable), "no input variable '" + variable + "' in " +
                                                           o.file +
                                                           "; its inputs: " + names_of(sys.inputs));
  for (const auto& v : sys.inputs) {
    const auto it = mapped.find(v.name);
    if (it == mapped.end())
      throw input_error("inputs",
                        "input variable '" + v.name + "' of " + o.file +
                            " has no feature; map it to one of: " + known_step_features());
    m_features.push_back(it->second);
    m_skip_jumps = m_skip_jumps || !defined(it->second, jump);
    bool seen = false;
    for (const std::size_t k : m_objective_inputs)
      seen = seen || m_features[k] == it->second;
    if (!seen) m_objective_inputs.push_back(m_features.size() - 1);
  }
  const auto out = sys.find_output(o.output);
  if (!out)
    throw input_error("output", "no output variable '" + o.output + "' in " + o.file +
                                    "; its outputs: " + names_of(sys.outputs));
  m_output = *out;
  m_state = m_engine->make_state();
  m_in.assign(m_engine->input_count(), 0.0);
  m_out.assign(m_engine->output_count(), 0.0);
  m_feature_sums.assign(m_objective_inputs.size(), 0.0);
}

std::vector<std::string> fuzzy_rules::objective_names() const {
  std::vector<std::string> names{"mean_step_score", "balls_reached"};
  for (const std::size_t k : m_objective_inputs)
    names.push_back("mean_" + std::string(name_of(m_features[k])));
  return names;
}

void fuzzy_rules::begin() {
  m_state.restart();
  m_scored = 0;
  m_reached = 0;
  m_score_sum = 0.0;
  std::fill(m_feature_sums.begin(), m_feature_sums.end(), 0.0);
}

void fuzzy_rules::observe(const sim::observation& before, const sim::command&,
                          const sim::observation& after) noexcept {
  if (after.events.ball_reached) ++m_reached;
  if (m_skip_jumps && (after.events.ball_reached || after.events.ball_respawned)) return;
  for (std::size_t i = 0; i < m_features.size(); ++i)
    m_in[i] = step_feature_value(m_features[i], before, after, m_close_m);
  m_engine->process(m_state, m_in.data(), m_out.data());
  const double y = m_out[m_output];
  m_score_sum += std::isfinite(y) ? y : 0.0;
  ++m_scored;
  for (std::size_t k = 0; k < m_objective_inputs.size(); ++k)
    m_feature_sums[k] += m_in[m_objective_inputs[k]];
}

episode_score fuzzy_rules::finish() {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(m_scored);
  const double mean = m_scored > 0 ? m_score_sum / n : nan;
  episode_score s;
  s.score = (m_scored > 0 ? mean : 0.0) + m_reach_bonus * static_cast<double>(m_reached);
  s.objectives = {mean, static_cast<double>(m_reached)};
  for (const double sum : m_feature_sums)
    s.objectives.push_back(m_scored > 0 ? sum / n : nan);
  return s;
}

namespace {

fitness_function_ptr make_fuzzy_rules(const nlohmann::json& p) {
  return std::make_unique<fuzzy_rules>(fuzzy_rules_options_from_json(p));
}

// Checking the system while resolving lets `gnp config validate` catch a bad file or mapping.
nlohmann::json check_fuzzy_rules(nlohmann::json p, const std::string& path) {
  try {
    make_fuzzy_rules(p);
  } catch (const input_error& e) {
    throw e.nested(path);
  }
  return p;
}

}  // namespace

fitness_function_registry_entry fuzzy_rules_entry(std::string id, std::string doc,
                                                  const fuzzy_rules_options& defaults) {
  return {std::move(id), std::move(doc), fuzzy_rules_schema(defaults), make_fuzzy_rules,
          check_fuzzy_rules};
}

namespace {
[[maybe_unused]] const bool fuzzy_rules_registered = [] {
  fitness_function_registry().add(fuzzy_rules_entry(
      "fuzzy-rules",
      "per-step score from a fuzzy rule base over chosen step features, averaged, plus a bonus "
      "per ball reached (defaults: those of ball-pursuit-fuzzy)",
      ball_pursuit_fuzzy_defaults()));
  return true;
}();
}  // namespace

}  // namespace gnp::fitness

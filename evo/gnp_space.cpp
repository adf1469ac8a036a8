#include "evo/gnp_space.hpp"

#include <set>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace gnp::evo {

nlohmann::json gnp_space::default_library() {
  return nlohmann::json::array({"ball-angle", "ball-distance", "wall-distance", "wall-angle",
                                "heading", "forward-slow", "forward-medium", "forward-fast",
                                "turn-left-small", "turn-left-large", "turn-right-small",
                                "turn-right-large", "stop", "reverse"});
}

const schema& gnp_space::param_schema() {
  static const schema s = [] {
    const rl_options rl;
    const execution_options ex;
    schema t;
    t.add({"library",
           param_type::array,
           default_library(),
           {},
           {},
           {},
           "node library: node function ids or {id, params, name, count} (see gnp list)"});
    t.integer("nodes_per_function", 3, 1, 10000, "nodes per library entry without a count");
    t.integer("sub_nodes", 1, 1, 64, "sub-nodes per node; 1: plain GNP, more: GNP-RL");
    t.integer("judgment_time", ex.judgment_time, 0, 1000000, "time delay of a judgment node");
    t.integer("processing_time", ex.processing_time, 0, 1000000, "time delay of a processing node");
    t.integer("step_budget", ex.step_budget, 1, 1000000, "time units per control step");
    t.integer("max_nodes_per_step", ex.max_nodes_per_step, 1, 1000000,
              "guard: most nodes executed in one control step");
    t.boolean("learning", rl.learning, "GNP-RL: update Q-values online (Sarsa)");
    t.any("learner", nlohmann::json::object(),
          "GNP-RL learner: alpha, gamma, lambda, traces, trace_cutoff, initial_q, policy "
          "(rl/learner_params.hpp)");
    t.boolean("fuzzy_judgments", ex.fuzzy_judgments,
              "draw judgment branches with probability proportional to membership");
    t.number("fuzzy_width", ex.fuzzy_width, 0.0, 1.0,
             "width of the membership ramps, as a fraction of the gap between thresholds");
    return t;
  }();
  return s;
}

// GNP-RL's parameters were top-level keys of their own names (epsilon, alpha, gamma, lambda,
// replacing_traces, q_init) before they became the learning controllers' `learner` object. Runs
// and checkpoints written then hold them in their resolved configs, so they are read as the
// learner they mean; a config may not give both forms.
nlohmann::json gnp_space::upgrade_params(const nlohmann::json& params) {
  // Each earlier key and the learner key it became.
  static const std::pair<const char*, const char*> moved[] = {{"alpha", "alpha"},
                                                              {"gamma", "gamma"},
                                                              {"lambda", "lambda"},
                                                              {"q_init", "initial_q"},
                                                              {"replacing_traces", "traces"},
                                                              {"epsilon", "policy"}};
  if (!params.is_object()) return params;
  nlohmann::json out = params;
  nlohmann::json learner = nlohmann::json::object();
  for (const auto& [key, as] : moved) {
    if (!out.contains(key)) continue;
    if (params.contains("learner"))
      throw input_error(
          key, std::string("is the earlier form of learner.") + as + "; give learner only");
    const nlohmann::json value = out.at(key);
    out.erase(key);
    if (std::string(key) == "replacing_traces") {
      if (!value.is_boolean()) throw input_error(key, "must be a boolean");
      learner[as] = value.get<bool>() ? "replacing" : "accumulating";
    } else if (std::string(key) == "epsilon") {
      if (!value.is_number() || !(value.get<double>() >= 0.0 && value.get<double>() <= 1.0))
        throw input_error(key, "must be a number in [0, 1]");
      learner[as] = {{"kind", "epsilon_greedy"},
                     {"schedule", {{"kind", "constant"}, {"start", value}}}};
    } else {
      learner[as] = value;
    }
  }
  if (!learner.empty()) out["learner"] = std::move(learner);
  return out;
}

gnp_space::gnp_space(const nlohmann::json& params) {
  const nlohmann::json p = param_schema().resolve(upgrade_params(params), "");
  const auto per_function = static_cast<std::size_t>(p.at("nodes_per_function").get<long long>());
  m_sub_nodes = static_cast<std::size_t>(p.at("sub_nodes").get<long long>());
  m_exec.judgment_time = static_cast<std::uint32_t>(p.at("judgment_time").get<long long>());
  m_exec.processing_time = static_cast<std::uint32_t>(p.at("processing_time").get<long long>());
  m_exec.step_budget = static_cast<std::uint32_t>(p.at("step_budget").get<long long>());
  m_exec.max_nodes_per_step =
      static_cast<std::uint32_t>(p.at("max_nodes_per_step").get<long long>());
  m_exec.fuzzy_judgments = p.at("fuzzy_judgments").get<bool>();
  m_exec.fuzzy_width = p.at("fuzzy_width").get<double>();
  m_rl.learning = p.at("learning").get<bool>();
  m_rl.learner = rl::learner_params::parse(p.at("learner"), "learner");

  const nlohmann::json& lib = p.at("library");
  std::set<std::string> names;
  for (std::size_t i = 0; i < lib.size(); ++i) {
    const std::string path = join_path("library", i);
    library_entry e;
    nlohmann::json ref = lib[i];
    e.count = per_function;
    if (ref.is_object()) {
      for (const auto& [key, value] : ref.items())
        if (key != "id" && key != "params" && key != "name" && key != "count")
          throw input_error(join_path(path, key), "unknown key (id, params, name, count)");
      if (ref.contains("count")) {
        const auto& c = ref.at("count");
        if (!c.is_number_integer() || c.get<long long>() < 0)
          throw input_error(join_path(path, "count"), "must be an integer >= 0, got " + c.dump());
        e.count = static_cast<std::size_t>(c.get<long long>());
      }
      if (ref.contains("name")) {
        if (!ref.at("name").is_string() || ref.at("name").get<std::string>().empty())
          throw input_error(join_path(path, "name"), "must be a non-empty string");
        e.name = ref.at("name").get<std::string>();
      }
      ref.erase("count");
      ref.erase("name");
    }
    const nlohmann::json resolved = node_function_registry().resolve(ref, path);
    e.id = resolved.at("id").get<std::string>();
    e.params = resolved.at("params");
    if (e.name.empty()) e.name = e.id;
    if (e.name == "start") throw input_error(join_path(path, "name"), "'start' is reserved");
    if (!names.insert(e.name).second)
      throw input_error(join_path(path, "name"),
                        "'" + e.name + "' is used twice; give one of them another name");
    node_function_ptr fn = node_function_registry().create(resolved, path);
    e.type = fn->type();
    if (e.type == node_type::start)
      throw input_error(join_path(path, "id"), "a node function cannot be a start node");
    e.branches = fn->branches();
    if (e.type == node_type::judgment && e.branches < 2)
      throw input_error(join_path(path, "id"), "a judgment needs at least 2 branches");
    e.uses_param = fn->uses_param();
    e.prototype = std::shared_ptr<const node_function>(std::move(fn));
    (e.type == node_type::judgment ? m_judgments : m_processings)
        .push_back(static_cast<std::uint32_t>(m_library.size()));
    m_node_count += e.count;
    m_library.push_back(std::move(e));
  }
  if (m_processings.empty()) throw input_error("library", "needs at least one processing function");
  // A graph without a processing node never acts: the robot would stand still whatever evolves.
  std::uint64_t processing_nodes = 0;
  for (const std::uint32_t i : m_processings)
    processing_nodes += m_library[i].count;
  if (processing_nodes == 0)
    throw input_error("library", "gives no processing node: every processing function has count 0");
  if (m_node_count < 2)
    throw input_error("library", "the counts give " + std::to_string(m_node_count) +
                                     " nodes; at least 2 are needed besides the start node");
  m_node_count += 1;  // the start node
}

const library_entry* gnp_space::find(const std::string& name) const noexcept {
  for (const auto& e : m_library)
    if (e.name == name) return &e;
  return nullptr;
}

std::uint32_t gnp_space::random_connection(std::uint32_t from, rng& r) const noexcept {
  const auto n = static_cast<std::uint64_t>(m_node_count);
  if (from == 0) return static_cast<std::uint32_t>(1 + r.below(n - 1));
  auto k = static_cast<std::uint32_t>(1 + r.below(n - 2));
  if (k >= from) ++k;
  return k;
}

sub_node gnp_space::random_sub(std::uint32_t entry, std::uint32_t from, rng& r) const {
  const library_entry& e = m_library[entry];
  sub_node s;
  s.function = e.name;
  s.param = r.uniform();
  s.q = m_rl.learner.initial_q;
  s.connections.resize(static_cast<std::size_t>(e.branches));
  for (auto& c : s.connections)
    c = random_connection(from, r);
  return s;
}

void gnp_space::bind_models(model_source& models) {
  // Each library entry gets a bound copy: prototypes are shared, read-only, by every program
  // built from the space.
  for (auto& e : m_library) {
    node_function_ptr bound = e.prototype->clone();
    bound->bind_models(models);
    e.prototype = std::shared_ptr<const node_function>(std::move(bound));
  }
}

gnp_genome gnp_space::random(rng& r) const {
  gnp_genome g;
  g.nodes.reserve(m_node_count);
  gnp_node start;
  start.type = node_type::start;
  start.time_delay = 0;
  start.subs.push_back({"start", 0.0, 0.0, {random_connection(0, r)}});
  g.nodes.push_back(std::move(start));
  for (std::uint32_t entry = 0; entry < m_library.size(); ++entry) {
    const library_entry& e = m_library[entry];
    const auto& same = functions_of(e.type);
    for (std::size_t k = 0; k < e.count; ++k) {
      const auto index = static_cast<std::uint32_t>(g.nodes.size());
      gnp_node node;
      node.type = e.type;
      node.time_delay = time_delay(e.type);
      node.subs.push_back(random_sub(entry, index, r));
      for (std::size_t s = 1; s < m_sub_nodes; ++s)
        node.subs.push_back(random_sub(same[r.below(same.size())], index, r));
      g.nodes.push_back(std::move(node));
    }
  }
  return g;
}

void gnp_space::validate(const gnp_genome& g) const {
  validate_structure(g);
  for (std::size_t i = 1; i < g.nodes.size(); ++i) {
    const gnp_node& node = g.nodes[i];
    for (std::size_t s = 0; s < node.subs.size(); ++s) {
      const sub_node& sub = node.subs[s];
      const std::string path = join_path(join_path(join_path("nodes", i), "subs"), s);
      const library_entry* e = find(sub.function);
      if (e == nullptr)
        throw input_error(join_path(path, "function"),
                          "'" + sub.function + "' is not in the node library");
      if (e->type != node.type)
        throw input_error(join_path(path, "function"), "'" + sub.function + "' is a " +
                                                           to_string(e->type) + " function in a " +
                                                           to_string(node.type) + " node");
      if (static_cast<int>(sub.connections.size()) != e->branches)
        throw input_error(join_path(path, "connections"),
                          "'" + sub.function + "' has " + std::to_string(e->branches) +
                              " branches, got " + std::to_string(sub.connections.size()) +
                              " connections");
    }
  }
}

}  // namespace gnp::evo

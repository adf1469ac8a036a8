#include "evo/gnp_operators.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/experiment_kind.hpp"
#include "core/stages/standard_stages.hpp"

namespace gnp::evo {

namespace {

std::uint32_t entry_index(const gnp_space& space, const std::string& name) {
  const library_entry* e = space.find(name);
  if (e == nullptr) throw std::runtime_error("node function '" + name + "' is not in the library");
  return static_cast<std::uint32_t>(e - space.library().data());
}

/// Another entry of the same type as `current`, uniform; `current` when it is the only one.
std::uint32_t other_function(const gnp_space& space, std::uint32_t current, rng& r) {
  const auto& same = space.functions_of(space.library()[current].type);
  if (same.size() < 2) return current;
  std::uint32_t pick = same[r.below(same.size() - 1)];
  if (pick == current) pick = same.back();
  return pick;
}

double moved_param(double p, double sd, rng& r) {
  return std::clamp(p + sd * r.normal(), 0.0, 1.0);
}

std::uint32_t other_connection(const gnp_space& space, std::uint32_t from, std::uint32_t current,
                               rng& r) {
  // n - 2 candidates besides `from`; pick one of those that also differ from `current`.
  const std::size_t n = space.node_count();
  if (n <= (from == 0 ? 2u : 3u)) return current;
  for (;;) {
    const std::uint32_t c = space.random_connection(from, r);
    if (c != current) return c;
  }
}

}  // namespace

void change_function(const gnp_space& space, gnp_genome& g, std::uint32_t i, std::size_t s,
                     std::uint32_t entry, rng& r) {
  sub_node& sub = g.nodes[i].subs[s];
  const library_entry& e = space.library()[entry];
  sub.function = e.name;
  sub.q = space.rl().learner.initial_q;
  const auto old = sub.connections.size();
  sub.connections.resize(static_cast<std::size_t>(e.branches));
  for (std::size_t k = old; k < sub.connections.size(); ++k)
    sub.connections[k] = space.random_connection(i, r);
}

std::pair<gnp_genome, gnp_genome> node_crossover::apply(const gnp_genome& a, const gnp_genome& b,
                                                        rng& r) const {
  if (a.size() != b.size())
    throw std::runtime_error("gnp-crossover: parents of " + std::to_string(a.size()) + " and " +
                             std::to_string(b.size()) + " nodes");
  (void)m_space;
  std::pair<gnp_genome, gnp_genome> out{a, b};
  for (std::size_t i = 0; i < a.size(); ++i)
    if (r.uniform() < m_probability) std::swap(out.first.nodes[i], out.second.nodes[i]);
  return out;
}

void gnp_mutation::apply(gnp_genome& g, rng& r) const {
  for (std::uint32_t i = 0; i < g.size(); ++i) {
    gnp_node& node = g.nodes[i];
    for (std::size_t s = 0; s < node.subs.size(); ++s) {
      if (node.type != node_type::start) {
        if (r.uniform() < m_rates.function) {
          const std::uint32_t cur = entry_index(m_space, node.subs[s].function);
          const std::uint32_t next = other_function(m_space, cur, r);
          if (next != cur) change_function(m_space, g, i, s, next, r);
        }
        if (r.uniform() < m_rates.param && m_space.find(node.subs[s].function)->uses_param)
          node.subs[s].param = moved_param(node.subs[s].param, m_rates.param_sd, r);
      }
      for (auto& c : node.subs[s].connections)
        if (r.uniform() < m_rates.connection) c = m_space.random_connection(i, r);
    }
  }
}

void single_gene_move::apply(gnp_genome& g, rng& r) const {
  move(g, r, nullptr);
}

void single_gene_move::apply_within(gnp_genome& g, rng& r,
                                    const std::vector<std::uint32_t>& used) const {
  move(g, r, used.empty() ? nullptr : &used);
}

void single_gene_move::move(gnp_genome& g, rng& r, const std::vector<std::uint32_t>* nodes) const {
  // The nodes a move may change, ascending: every node, or those of `nodes` in the genome.
  const std::size_t count = nodes != nullptr ? nodes->size() : g.size();
  const auto node_at = [&](std::size_t k) -> std::uint32_t {
    return nodes != nullptr ? (*nodes)[k] : static_cast<std::uint32_t>(k);
  };
  // Count the genes of each kind, then pick one uniformly among the allowed kinds.
  std::size_t connections = 0, functions = 0, params = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (node_at(k) >= g.size()) continue;
    const gnp_node& node = g.nodes[node_at(k)];
    for (const auto& sub : node.subs) {
      connections += sub.connections.size();
      if (node.type == node_type::start) continue;
      ++functions;
      if (m_space.find(sub.function)->uses_param) ++params;
    }
  }
  std::size_t total = 0;
  if (m_kind != kind::function) total += connections;
  if (m_kind != kind::connection) total += functions + (m_kind == kind::any ? params : 0);
  if (total == 0) return;
  std::size_t pick = r.below(total);
  const bool want_connection = m_kind != kind::function;
  const bool want_function = m_kind != kind::connection;
  const bool want_param = m_kind == kind::any;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t i = node_at(k);
    if (i >= g.size()) continue;
    gnp_node& node = g.nodes[i];
    for (std::size_t s = 0; s < node.subs.size(); ++s) {
      sub_node& sub = node.subs[s];
      if (want_connection) {
        if (pick < sub.connections.size()) {
          sub.connections[pick] = other_connection(m_space, i, sub.connections[pick], r);
          return;
        }
        pick -= sub.connections.size();
      }
      if (node.type == node_type::start) continue;
      const library_entry* e = m_space.find(sub.function);
      if (want_function) {
        if (pick == 0) {
          const auto cur = static_cast<std::uint32_t>(e - m_space.library().data());
          const std::uint32_t next = other_function(m_space, cur, r);
          if (next != cur)
            change_function(m_space, g, i, s, next, r);
          else
            sub.param = moved_param(sub.param, m_param_sd, r);
          return;
        }
        --pick;
      }
      if (want_param && e->uses_param) {
        if (pick == 0) {
          sub.param = moved_param(sub.param, m_param_sd, r);
          return;
        }
        --pick;
      }
    }
  }
}

namespace {

nlohmann::json default_pipeline() {
  return nlohmann::json::parse(R"([
    {"id": "evaluate"},
    {"id": "log"},
    {"id": "checkpoint"},
    {"id": "select", "params": {"tournament_size": 6}},
    {"id": "vary", "params": {"elites": 1, "mutation_offspring": 179,
                              "mutate_crossover_offspring": false,
                              "crossover": "gnp-crossover", "mutation": "gnp-mutation"}}
  ])");
}

using G = gnp_genome;

schema rates_schema(bool connection, bool function) {
  schema s;
  if (connection) s.number("connection_rate", 0.01, 0.0, 1.0, "Pm per connection gene");
  if (function) {
    s.number("function_rate", 0.01, 0.0, 1.0, "Pm per sub-node function gene");
    s.number("param_rate", 0.01, 0.0, 1.0, "Pm per used param gene");
  }
  if (function) s.number("param_sd", 0.1, 0.0, 10.0, "standard deviation of a param move");
  return s;
}

mutation_rates rates_from(const nlohmann::json& p) {
  mutation_rates m{0.0, 0.0, 0.0, 0.1};
  if (p.contains("connection_rate")) m.connection = p.at("connection_rate").get<double>();
  if (p.contains("function_rate")) m.function = p.at("function_rate").get<double>();
  if (p.contains("param_rate")) m.param = p.at("param_rate").get<double>();
  if (p.contains("param_sd")) m.param_sd = p.at("param_sd").get<double>();
  return m;
}

[[maybe_unused]] const bool gnp_operators_registered = [] {
  crossover_registry<G>().add(
      {"gnp-crossover", "Uniform node-wise crossover: nodes swapped with probability Pc.",
       schema().number("probability", 0.1, 0.0, 1.0, "Pc: probability per node of a swap"),
       [](const nlohmann::json& p, const gnp_space& s) -> std::unique_ptr<crossover<G>> {
         return std::make_unique<node_crossover>(s, p.at("probability").get<double>());
       }});
  auto add_mutation = [](const char* id, const char* doc, bool connection, bool function) {
    mutation_registry<G>().add(
        {id, doc, rates_schema(connection, function),
         [](const nlohmann::json& p, const gnp_space& s) -> std::unique_ptr<mutation<G>> {
           return std::make_unique<gnp_mutation>(s, rates_from(p));
         }});
  };
  add_mutation("gnp-mutation", "Connection, function and param mutation, each gene with rate Pm.",
               true, true);
  add_mutation("connection-mutation", "Each connection redirected with rate Pm.", true, false);
  add_mutation("function-mutation", "Each function (Q reset) and param changed with rate Pm.",
               false, true);
  auto add_move = [](const char* id, const char* doc, single_gene_move::kind k) {
    mutation_registry<G>().add(
        {id, doc, schema().number("param_sd", 0.1, 0.0, 10.0, "standard deviation of a param move"),
         [k](const nlohmann::json& p, const gnp_space& s) -> std::unique_ptr<mutation<G>> {
           return std::make_unique<single_gene_move>(s, k, p.at("param_sd").get<double>());
         }});
  };
  add_move("single-connection", "Hill-climbing move: one connection redirected.",
           single_gene_move::kind::connection);
  add_move("single-function", "Hill-climbing move: one sub-node gets another function.",
           single_gene_move::kind::function);
  add_move("single-gene", "Hill-climbing move: one connection, function or param changed.",
           single_gene_move::kind::any);
  add_move("single-connection-or-function",
           "Hill-climbing move: one connection redirected or one sub-node's function changed.",
           single_gene_move::kind::structure);
  register_standard_stages<G>(nlohmann::json{{"id", "single-connection-or-function"}});
  static const basic_experiment_kind<G> kind(default_pipeline());
  add_experiment_kind("gnp", &kind);
  return true;
}();

}  // namespace
}  // namespace gnp::evo

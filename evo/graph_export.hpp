#pragma once
// Introspection of a GNP genome: which nodes can run at all, and the graph as Graphviz DOT or as
// JSON, optionally with the visit counts an executor recorded (gnp_program::node_visits and
// sub_visits).

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evo/gnp_genome.hpp"

namespace gnp::evo {

/// Visit counts per node and per sub-node (node-major order), as a gnp_program records them.
struct visit_counts {
  std::vector<std::uint64_t> nodes;
  std::vector<std::uint64_t> subs;
};

/// True for every node reachable from the start node along any sub-node's connections.
std::vector<bool> reachable_nodes(const gnp_genome& g);

/// The graph in DOT: one box (processing) or diamond-ish ellipse (judgment) per node labelled
/// "index: function" per sub-node (param, Q and visits), one edge per connection labelled by its
/// branch; nodes never visited (or, without counts, unreachable) are grey and dashed.
std::string to_dot(const gnp_genome& g, const visit_counts* visits = nullptr);

/// {"nodes": [{index, type, time_delay, reachable, visits?, subs: [{function, param, q,
/// connections, visits?}]}], "unreachable": [...], "unused": [...] (with counts: never visited),
/// "counts": {"nodes", "judgment", "processing", "reachable", "used"}}.
nlohmann::json structure_json(const gnp_genome& g, const visit_counts* visits = nullptr);

}  // namespace gnp::evo

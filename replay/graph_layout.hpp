#pragma once
// A drawing of a GNP graph for the replay page: the nodes, shapes, labels and edges of
// `gnp show --dot` (evo/graph_export.hpp), laid out left to right in layers the way Graphviz's
// `dot` lays out that file (rankdir=LR), computed here so the page needs no Graphviz.
//
// Layers: a node's layer is its breadth-first distance from the start node along the
// connections. Within a layer the order starts as the breadth-first order and is improved by
// barycentre sweeps (each node moves towards the mean position of its neighbours in the other
// layers), which removes most edge crossings. Nodes the start cannot reach follow in index
// order, in as many extra columns as keep them no taller than the reachable part.
// Forward edges leave a node's right side and enter the target's left side; edges to the same
// or an earlier layer loop under the nodes. Coordinates are SVG pixels, y down.
//
// The input is the graph as `evo::structure_json` writes it:
//   {"nodes": [{"index", "type": "start"|"judgment"|"processing", "subs": [{"function",
//    "param", "q", "connections": [...]}, ...]}, ...], ...}
// which a trace carries as `controller.graph`.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gnp::replay {

struct graph_node_box {
  std::uint32_t index = 0;
  std::string type;                   ///< start, judgment or processing
  std::vector<std::string> lines;     ///< the DOT label, one line per sub-node
  double x = 0, y = 0, w = 0, h = 0;  ///< bounding box, px
};

struct graph_edge_path {
  std::uint32_t from = 0, to = 0;
  std::string label;  ///< the DOT edge label (judgment branch, `s<k>:` for sub-nodes); may be empty
  std::string d;      ///< SVG path data
  double label_x = 0, label_y = 0;
};

struct graph_drawing {
  double width = 0, height = 0;       ///< px
  std::vector<graph_node_box> nodes;  ///< by index
  std::vector<graph_edge_path> edges;
};

/// The label lines of one node, as to_dot writes them without visit counts: `3: ball_angle
/// p=0.5` for the first sub-node, `stop p=0.5` for the next ones (each with ` q=...` when the
/// node has several sub-nodes or a nonzero Q-value), `0: start` for the start node.
std::vector<std::string> node_label(const nlohmann::json& node, std::size_t index);

/// Lays out a graph; throws `gnp::input_error` at `path` for a graph that is not a GNP graph
/// (no nodes, a first node that is not the start, an index out of place, a connection to no
/// node).
graph_drawing layout_graph(const nlohmann::json& graph, const std::string& path);

}  // namespace gnp::replay

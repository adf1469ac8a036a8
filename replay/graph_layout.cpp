#include "replay/graph_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <numeric>

#include "core/error.hpp"

namespace gnp::replay {
namespace {

using nlohmann::json;

constexpr double char_px = 5.8;  // mean advance of 10 px Helvetica
constexpr double line_px = 12.0;
constexpr double layer_gap_px = 44.0;
constexpr double node_gap_px = 14.0;
constexpr double margin_px = 12.0;
constexpr double loop_drop_px = 28.0;

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

/// SVG path data of one cubic Bezier from (x0, y0) to (x3, y3), in pixels.
std::string cubic(double x0, double y0, double x1, double y1, double x2, double y2, double x3,
                  double y3) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "M%.1f,%.1f C%.1f,%.1f %.1f,%.1f %.1f,%.1f", x0, y0, x1, y1, x2,
                y2, x3, y3);
  return buf;
}

const json& member(const json& j, const char* key, const std::string& path) {
  if (!j.is_object() || !j.contains(key))
    throw input_error(path, std::string("missing \"") + key + "\"");
  return j.at(key);
}

struct parsed_node {
  std::string type;
  std::vector<std::vector<std::uint32_t>> connections;  ///< per sub-node
};

std::vector<parsed_node> parse(const json& graph, const std::string& path) {
  const json& nodes = member(graph, "nodes", path);
  const std::string npath = path + ".nodes";
  if (!nodes.is_array() || nodes.empty()) throw input_error(npath, "must be a non-empty array");
  std::vector<parsed_node> out(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string p = join_path(npath, i);
    const json& n = nodes[i];
    const json& index = member(n, "index", p);
    if (!index.is_number_unsigned() || index.get<std::size_t>() != i)
      throw input_error(p + ".index", "must be " + std::to_string(i) + ", got " + index.dump());
    const json& type = member(n, "type", p);
    if (type != "start" && type != "judgment" && type != "processing")
      throw input_error(p + ".type", "must be start, judgment or processing, got " + type.dump());
    out[i].type = type.get<std::string>();
    if ((i == 0) != (out[i].type == "start"))
      throw input_error(p + ".type",
                        i == 0 ? "node 0 must be the start node" : "only node 0 is the start node");
    const json& subs = member(n, "subs", p);
    if (!subs.is_array() || subs.empty())
      throw input_error(p + ".subs", "must be a non-empty array");
    for (std::size_t s = 0; s < subs.size(); ++s) {
      const std::string sp = join_path(p + ".subs", s);
      if (out[i].type != "start") {
        if (!member(subs[s], "function", sp).is_string())
          throw input_error(sp + ".function", "must be a string");
        if (!member(subs[s], "param", sp).is_number())
          throw input_error(sp + ".param", "must be a number");
        if (subs[s].contains("q") && !subs[s].at("q").is_number())
          throw input_error(sp + ".q", "must be a number");
      }
      const json& c = member(subs[s], "connections", sp);
      if (!c.is_array() || c.empty())
        throw input_error(sp + ".connections", "must be a non-empty array");
      std::vector<std::uint32_t> to;
      for (std::size_t k = 0; k < c.size(); ++k) {
        if (!c[k].is_number_unsigned() || c[k].get<std::size_t>() >= nodes.size())
          throw input_error(join_path(sp + ".connections", k), "must be a node index below " +
                                                                   std::to_string(nodes.size()) +
                                                                   ", got " + c[k].dump());
        to.push_back(c[k].get<std::uint32_t>());
      }
      out[i].connections.push_back(std::move(to));
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> node_label(const json& node, std::size_t index) {
  std::string prefix = std::to_string(index);
  prefix += ": ";
  if (node.at("type") == "start") return {prefix + "start"};
  std::vector<std::string> lines;
  const json& subs = node.at("subs");
  for (std::size_t s = 0; s < subs.size(); ++s) {
    const json& sub = subs[s];
    const double q = sub.contains("q") ? sub.at("q").get<double>() : 0.0;
    std::string line = s == 0 ? prefix : std::string();
    line += sub.at("function").get<std::string>();
    line += " p=";
    line += number(sub.at("param").get<double>());
    if (subs.size() > 1 || q != 0.0) {
      line += " q=";
      line += number(q);
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

graph_drawing layout_graph(const json& graph, const std::string& path) {
  const std::vector<parsed_node> nodes = parse(graph, path);
  const std::size_t n = nodes.size();
  graph_drawing d;
  d.nodes.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    graph_node_box& b = d.nodes[i];
    b.index = static_cast<std::uint32_t>(i);
    b.type = nodes[i].type;
    b.lines = node_label(graph.at("nodes")[i], i);
    std::size_t chars = 0;
    for (const auto& l : b.lines)
      chars = std::max(chars, l.size());
    const double tw = static_cast<double>(chars) * char_px;
    const double th = static_cast<double>(b.lines.size()) * line_px;
    if (b.type == "judgment") {
      b.w = tw * 1.1 + 22.0;
      b.h = th * 2.2 + 8.0;
    } else if (b.type == "start") {
      b.w = tw + 16.0;
      b.h = 24.0;
    } else {
      b.w = tw + 12.0;
      b.h = th + 8.0;
    }
  }

  // Layers by breadth-first distance from the start; the order of discovery seeds the order.
  constexpr std::size_t unset = static_cast<std::size_t>(-1);
  std::vector<std::size_t> layer(n, unset);
  std::vector<std::size_t> discovered;
  std::deque<std::size_t> queue{0};
  layer[0] = 0;
  while (!queue.empty()) {
    const std::size_t i = queue.front();
    queue.pop_front();
    discovered.push_back(i);
    for (const auto& sub : nodes[i].connections)
      for (const std::uint32_t t : sub)
        if (layer[t] == unset) {
          layer[t] = layer[i] + 1;
          queue.push_back(t);
        }
  }
  std::size_t layers = 0;
  for (const std::size_t l : layer)
    if (l != unset) layers = std::max(layers, l + 1);
  const bool unreachable = discovered.size() < n;
  for (std::size_t i = 0; i < n; ++i)
    if (layer[i] == unset) {
      layer[i] = layers;
      discovered.push_back(i);
    }
  if (unreachable) ++layers;

  std::vector<std::vector<std::size_t>> order(layers);
  for (const std::size_t i : discovered)
    order[layer[i]].push_back(i);

  // Neighbours in both directions, for the barycentre sweeps.
  std::vector<std::vector<std::size_t>> neighbours(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& sub : nodes[i].connections)
      for (const std::uint32_t t : sub) {
        neighbours[i].push_back(t);
        neighbours[t].push_back(i);
      }
  std::vector<double> position(n, 0.0);
  auto place = [&] {
    for (const auto& o : order)
      for (std::size_t k = 0; k < o.size(); ++k)
        position[o[k]] = (static_cast<double>(k) + 0.5) / static_cast<double>(o.size());
  };
  place();
  for (int sweep = 0; sweep < 8; ++sweep) {
    const bool down = sweep % 2 == 0;
    for (std::size_t step = 1; step < layers; ++step) {
      const std::size_t l = down ? step : layers - 1 - step;
      if (unreachable && l == layers - 1) continue;  // unreachable nodes stay in index order
      std::vector<std::pair<double, std::size_t>> keyed;
      for (const std::size_t i : order[l]) {
        double sum = 0.0;
        std::size_t count = 0;
        for (const std::size_t j : neighbours[i])
          if (layer[j] != l) {
            sum += position[j];
            ++count;
          }
        keyed.push_back({count > 0 ? sum / static_cast<double>(count) : position[i], i});
      }
      std::stable_sort(keyed.begin(), keyed.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      for (std::size_t k = 0; k < keyed.size(); ++k)
        order[l][k] = keyed[k].second;
      place();
    }
  }

  // Coordinates: layers are columns, each centred on the tallest one. The unreachable nodes
  // (sorted by index) fill as many columns as keep them no taller than the reachable part.
  std::vector<std::vector<std::size_t>> columns(order.begin(), order.end() - (unreachable ? 1 : 0));
  auto height_of = [&](const std::vector<std::size_t>& c) {
    double h = node_gap_px * static_cast<double>(c.size() - 1);
    for (const std::size_t i : c)
      h += d.nodes[i].h;
    return h;
  };
  double reachable_height = 0.0;
  for (const auto& c : columns)
    reachable_height = std::max(reachable_height, height_of(c));
  if (unreachable) {
    std::vector<std::size_t> rest = order.back();
    std::sort(rest.begin(), rest.end());
    const double limit = std::max(reachable_height, 6.0 * (40.0 + node_gap_px));
    columns.emplace_back();
    for (const std::size_t i : rest) {
      if (!columns.back().empty() && height_of(columns.back()) + node_gap_px + d.nodes[i].h > limit)
        columns.emplace_back();
      columns.back().push_back(i);
    }
  }
  std::vector<std::size_t> column_of(n, 0);
  double tallest = 0.0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    tallest = std::max(tallest, height_of(columns[c]));
    for (const std::size_t i : columns[c])
      column_of[i] = c;
  }
  double x = margin_px;
  for (const auto& c : columns) {
    double width = 0.0;
    for (const std::size_t i : c)
      width = std::max(width, d.nodes[i].w);
    double y = margin_px + 0.5 * (tallest - height_of(c));
    for (const std::size_t i : c) {
      graph_node_box& b = d.nodes[i];
      b.x = x + 0.5 * (width - b.w);
      b.y = y;
      y += b.h + node_gap_px;
    }
    x += width + layer_gap_px;
  }
  d.width = x - layer_gap_px + margin_px;
  double lowest = 0.0;

  for (std::size_t i = 0; i < n; ++i) {
    const graph_node_box& s = d.nodes[i];
    const bool judgment = s.type == "judgment";
    const std::size_t subs = nodes[i].connections.size();
    std::size_t outgoing = 0;
    for (const auto& c : nodes[i].connections)
      outgoing += c.size();
    std::size_t k_all = 0;
    for (std::size_t sub = 0; sub < subs; ++sub) {
      const auto& conns = nodes[i].connections[sub];
      for (std::size_t k = 0; k < conns.size(); ++k, ++k_all) {
        const graph_node_box& t = d.nodes[conns[k]];
        graph_edge_path e;
        e.from = static_cast<std::uint32_t>(i);
        e.to = conns[k];
        if (subs > 1) {
          e.label = 's';
          e.label += std::to_string(sub);
          if (judgment) e.label += ':';
        }
        if (judgment) e.label += std::to_string(k);
        // Branches leave the source spread over its right side, top to bottom in branch order.
        const double spread =
            outgoing > 1 ? std::min(0.5 * s.h, 6.0 * static_cast<double>(outgoing)) : 0.0;
        const double frac =
            outgoing > 1 ? static_cast<double>(k_all) / static_cast<double>(outgoing - 1) - 0.5
                         : 0.0;
        const double sy = s.y + 0.5 * s.h + frac * spread;
        if (column_of[e.to] > column_of[i]) {
          const double sx = s.x + s.w - (judgment ? 0.25 * s.w * std::abs(frac) : 0.0);
          const double tx = t.x;
          const double ty = t.y + 0.5 * t.h;
          const double c = 0.5 * (tx - sx);
          e.d = cubic(sx, sy, sx + c, sy, tx - c, ty, tx, ty);
          e.label_x = sx + 8.0;
          e.label_y = sy - 2.0;
        } else {
          // Back and same-layer edges loop under both nodes.
          const double sx = s.x + 0.5 * s.w + frac * 0.5 * s.w;
          const double sb = s.y + s.h - (judgment ? s.h * 0.5 * std::abs(frac) : 0.0);
          const double tx = t.x + 0.5 * t.w;
          const double tb = t.y + t.h;
          const double drop = std::max(sb, tb) + loop_drop_px + 0.04 * std::abs(tx - sx);
          // The lowest point of this cubic Bezier, at its middle.
          lowest = std::max(lowest, 0.75 * drop + 0.125 * (sb + tb));
          e.d = cubic(sx, sb, sx, drop, tx, drop, tx, tb);
          e.label_x = sx + 6.0;
          e.label_y = sb + 9.0;
        }
        d.edges.push_back(std::move(e));
      }
    }
  }
  d.height = std::max(margin_px + tallest, lowest) + margin_px;
  return d;
}

}  // namespace gnp::replay

#include "evo/graph_export.hpp"

#include <cstdio>
#include <sstream>

namespace gnp::evo {

std::vector<bool> reachable_nodes(const gnp_genome& g) {
  std::vector<bool> seen(g.size(), false);
  if (g.nodes.empty()) return seen;
  std::vector<std::uint32_t> stack{0};
  seen[0] = true;
  while (!stack.empty()) {
    const std::uint32_t i = stack.back();
    stack.pop_back();
    for (const auto& sub : g.nodes[i].subs)
      for (const std::uint32_t c : sub.connections)
        if (c < g.size() && !seen[c]) {
          seen[c] = true;
          stack.push_back(c);
        }
  }
  return seen;
}

namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

/// Used: visited when counts are given, reachable otherwise.
bool used(const std::vector<bool>& reach, const visit_counts* v, std::size_t i) {
  if (v != nullptr && i < v->nodes.size()) return v->nodes[i] > 0;
  return reach[i];
}

}  // namespace

std::string to_dot(const gnp_genome& g, const visit_counts* visits) {
  const auto reach = reachable_nodes(g);
  std::ostringstream out;
  out << "digraph gnp {\n  rankdir=LR;\n  node [fontname=\"Helvetica\", fontsize=10];\n";
  std::size_t sub_index = 0;
  std::vector<std::size_t> first_sub(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    first_sub[i] = sub_index;
    sub_index += g.nodes[i].subs.size();
  }
  for (std::size_t i = 0; i < g.size(); ++i) {
    const gnp_node& n = g.nodes[i];
    std::ostringstream label;
    label << i << ": ";
    if (n.type == node_type::start) {
      label << "start";
    } else {
      for (std::size_t s = 0; s < n.subs.size(); ++s) {
        const sub_node& sub = n.subs[s];
        if (s > 0) label << "\\n";
        label << sub.function << " p=" << number(sub.param);
        if (n.subs.size() > 1 || sub.q != 0.0) label << " q=" << number(sub.q);
        if (visits != nullptr && first_sub[i] + s < visits->subs.size())
          label << " (" << visits->subs[first_sub[i] + s] << ")";
      }
    }
    if (visits != nullptr && i < visits->nodes.size()) label << "\\nvisits " << visits->nodes[i];
    const char* shape = n.type == node_type::start      ? "circle"
                        : n.type == node_type::judgment ? "diamond"
                                                        : "box";
    out << "  n" << i << " [shape=" << shape << ", label=\"" << label.str() << "\"";
    if (!used(reach, visits, i)) out << ", style=dashed, color=grey, fontcolor=grey";
    out << "];\n";
  }
  for (std::size_t i = 0; i < g.size(); ++i) {
    const gnp_node& n = g.nodes[i];
    for (std::size_t s = 0; s < n.subs.size(); ++s)
      for (std::size_t k = 0; k < n.subs[s].connections.size(); ++k) {
        out << "  n" << i << " -> n" << n.subs[s].connections[k];
        const bool sub_label = n.subs.size() > 1;
        const bool branch_label = n.type == node_type::judgment;
        if (sub_label || branch_label) {
          out << " [label=\"";
          if (sub_label) out << "s" << s << (branch_label ? ":" : "");
          if (branch_label) out << k;
          out << "\"]";
        }
        out << ";\n";
      }
  }
  out << "}\n";
  return out.str();
}

nlohmann::json structure_json(const gnp_genome& g, const visit_counts* visits) {
  const auto reach = reachable_nodes(g);
  nlohmann::json nodes = nlohmann::json::array();
  nlohmann::json unreachable = nlohmann::json::array();
  nlohmann::json unused = nlohmann::json::array();
  std::size_t judgments = 0, processings = 0, reachable = 0, used_count = 0, sub_index = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const gnp_node& n = g.nodes[i];
    judgments += n.type == node_type::judgment;
    processings += n.type == node_type::processing;
    reachable += reach[i];
    nlohmann::json jn = {{"index", i},
                         {"type", to_string(n.type)},
                         {"time_delay", n.time_delay},
                         {"reachable", static_cast<bool>(reach[i])}};
    if (visits != nullptr && i < visits->nodes.size()) jn["visits"] = visits->nodes[i];
    nlohmann::json subs = nlohmann::json::array();
    for (const auto& sub : n.subs) {
      nlohmann::json js = {{"function", sub.function},
                           {"param", sub.param},
                           {"q", sub.q},
                           {"connections", sub.connections}};
      if (visits != nullptr && sub_index < visits->subs.size())
        js["visits"] = visits->subs[sub_index];
      ++sub_index;
      subs.push_back(std::move(js));
    }
    jn["subs"] = std::move(subs);
    nodes.push_back(std::move(jn));
    if (!reach[i]) unreachable.push_back(i);
    if (used(reach, visits, i))
      ++used_count;
    else
      unused.push_back(i);
  }
  return {{"nodes", nodes},
          {"unreachable", unreachable},
          {"unused", unused},
          {"counts",
           {{"nodes", g.size()},
            {"judgment", judgments},
            {"processing", processings},
            {"reachable", reachable},
            {"used", used_count}}}};
}

}  // namespace gnp::evo

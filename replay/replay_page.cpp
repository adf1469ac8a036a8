#include "replay/replay_page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "replay/graph_layout.hpp"
#include "replay/page_template.hpp"

namespace gnp::replay {
namespace {

using nlohmann::json;

/// `x` with at most `decimals` decimals, trailing zeros dropped: the page's arrays stay small.
void append_number(std::string& out, double x, int decimals) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  int end = n;
  if (decimals > 0) {
    while (end > 0 && buf[end - 1] == '0')
      --end;
    if (end > 0 && buf[end - 1] == '.') --end;
  }
  std::string_view s(buf, static_cast<std::size_t>(end));
  if (s == "-0") s = "0";
  out += s;
}

template <class F>
void append_array(std::string& out, const char* key, std::size_t n, int decimals, F value) {
  out += '"';
  out += key;
  out += "\":[";
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) out += ',';
    append_number(out, value(i), decimals);
  }
  out += "],";
}

std::string label_of(const json& j) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_object()) {
    if (j.contains("run") && j.at("run").is_string()) {
      std::string s = "run " + j.at("run").get<std::string>();
      if (j.contains("rank")) s += ", rank " + j.at("rank").dump();
      return s;
    }
    if (j.contains("model") && j.at("model").is_string())
      return "model " + j.at("model").get<std::string>();
    if (j.contains("id") && j.at("id").is_string()) {
      std::string s = j.at("id").get<std::string>();
      if (j.contains("params") && j.at("params").is_object() && j.at("params").contains("run"))
        s += " " + label_of(j.at("params"));
      return s;
    }
  }
  std::string s = j.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

std::string escape_html(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// The template with each marker replaced once; the markers are found in the template before
/// anything is inserted, so inserted text that happens to contain a marker stays as it is.
std::string fill(const std::string& page,
                 const std::vector<std::pair<std::string, std::string>>& with) {
  std::vector<std::pair<std::size_t, std::size_t>> at;  // position in `page`, index in `with`
  for (std::size_t i = 0; i < with.size(); ++i) {
    const std::size_t p = page.find(with[i].first);
    if (p == std::string::npos) throw std::logic_error("replay template lacks " + with[i].first);
    at.push_back({p, i});
  }
  std::sort(at.begin(), at.end());
  std::string out;
  std::size_t from = 0;
  for (const auto& [p, i] : at) {
    out.append(page, from, p - from);
    out += with[i].second;
    from = p + with[i].first.size();
  }
  out.append(page, from, std::string::npos);
  return out;
}

int event_bits(const sim::step_events& e) {
  return (e.ball_reached ? 1 : 0) | (e.ball_respawned ? 2 : 0) | (e.wall_contact ? 4 : 0) |
         (e.ball_contact ? 8 : 0) | (e.ball_wall_bounce ? 16 : 0) | (e.goal != 0 ? 32 : 0) |
         (e.episode_end ? 64 : 0);
}

json graph_json(const graph_drawing& g) {
  json nodes = json::array();
  for (const auto& n : g.nodes)
    nodes.push_back({{"index", n.index},
                     {"type", n.type},
                     {"lines", n.lines},
                     {"x", std::round(n.x * 10) / 10},
                     {"y", std::round(n.y * 10) / 10},
                     {"w", std::round(n.w * 10) / 10},
                     {"h", std::round(n.h * 10) / 10}});
  json edges = json::array();
  for (const auto& e : g.edges) {
    json j = {{"from", e.from},
              {"to", e.to},
              {"d", e.d},
              {"lx", std::round(e.label_x * 10) / 10},
              {"ly", std::round(e.label_y * 10) / 10}};
    if (!e.label.empty()) j["label"] = e.label;
    edges.push_back(std::move(j));
  }
  return {{"width", std::ceil(g.width)},
          {"height", std::ceil(g.height)},
          {"nodes", nodes},
          {"edges", edges}};
}

void append_episode(std::string& out, const sim::trace_episode& e, bool with_nodes) {
  const auto& st = e.steps;
  const std::size_t n = st.size();
  out += "{\"index\":" + std::to_string(e.index) + ",";
  append_array(out, "x", n, 5, [&](std::size_t i) { return st[i].obs.robot_x_m; });
  append_array(out, "y", n, 5, [&](std::size_t i) { return st[i].obs.robot_y_m; });
  append_array(out, "h", n, 3, [&](std::size_t i) { return st[i].obs.heading_deg; });
  append_array(out, "bx", n, 5, [&](std::size_t i) { return st[i].obs.ball_x_m; });
  append_array(out, "by", n, 5, [&](std::size_t i) { return st[i].obs.ball_y_m; });
  append_array(out, "bd", n, 4, [&](std::size_t i) { return st[i].obs.ball_distance_m; });
  append_array(out, "wd", n, 4, [&](std::size_t i) { return st[i].obs.wall_distance_m; });
  append_array(out, "wc", n, 5, [&](std::size_t i) { return st[i].obs.wall_clearance_m; });
  append_array(out, "ev", n, 0,
               [&](std::size_t i) { return static_cast<double>(event_bits(st[i].obs.events)); });
  auto mode = [&](std::size_t i) {
    if (!st[i].cmd) return 0.0;
    return st[i].cmd->mode == sim::command_mode::steer ? 1.0 : 2.0;
  };
  append_array(out, "cm", n, 0, mode);
  append_array(out, "c1", n, 4, [&](std::size_t i) {
    if (!st[i].cmd) return 0.0;
    return st[i].cmd->mode == sim::command_mode::steer ? st[i].cmd->speed_mps : st[i].cmd->left_mps;
  });
  append_array(out, "c2", n, 4, [&](std::size_t i) {
    if (!st[i].cmd) return 0.0;
    return st[i].cmd->mode == sim::command_mode::steer ? st[i].cmd->steer_deg
                                                       : st[i].cmd->right_mps;
  });
  if (with_nodes) {
    out += "\"nodes\":[";
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) out += ',';
      out += '[';
      for (std::size_t k = 0; k < st[i].nodes.size(); ++k) {
        if (k > 0) out += ',';
        out += std::to_string(st[i].nodes[k]);
      }
      out += ']';
    }
    out += "],";
  } else {
    out += "\"nodes\":null,";
  }
  // Actions repeat from step to step: each distinct text is stored once.
  std::map<std::string, std::size_t> ids;
  json acts = json::array();
  std::vector<double> act(n, -1.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (st[i].action.empty()) continue;
    const auto [it, added] = ids.emplace(st[i].action, ids.size());
    if (added) acts.push_back(st[i].action);
    act[i] = static_cast<double>(it->second);
  }
  if (acts.empty()) {
    out += "\"act\":null,\"acts\":[],";
  } else {
    append_array(out, "act", n, 0, [&](std::size_t i) { return act[i]; });
    out += "\"acts\":" + acts.dump() + ",";
  }
  out += "\"metrics\":" + e.metrics.dump() + "}";
}

}  // namespace

std::string replay_html(const sim::trace_document& trace) {
  std::optional<graph_drawing> graph;
  if (trace.controller.is_object() && trace.controller.contains("graph") &&
      !trace.controller.at("graph").is_null())
    graph = layout_graph(trace.controller.at("graph"), "controller.graph");
  std::size_t record = 0;
  bool any_nodes = false;
  for (const auto& e : trace.episodes)
    for (const auto& s : e.steps) {
      for (std::size_t k = 0; k < s.nodes.size(); ++k) {
        if (!graph)
          throw input_error(join_path(join_path("records", record), "nodes"),
                            "the trace has node indices but no controller.graph");
        if (s.nodes[k] >= graph->nodes.size())
          throw input_error(join_path(join_path(join_path("records", record), "nodes"), k),
                            "the graph has no node " + std::to_string(s.nodes[k]) + " (it has " +
                                std::to_string(graph->nodes.size()) + ")");
      }
      any_nodes = any_nodes || !s.nodes.empty();
      ++record;
    }

  const json spec = trace.controller.is_object() && trace.controller.contains("spec")
                        ? trace.controller.at("spec")
                        : trace.controller;
  std::string who = spec.is_null() ? "a controller" : label_of(spec);
  std::string where = trace.scenario.is_null() ? "" : " on " + label_of(trace.scenario);
  const std::string title = "gnp replay: " + who + where;
  std::size_t steps = 0;
  for (const auto& e : trace.episodes)
    steps += e.steps.size() - 1;
  char subtitle[256];
  std::snprintf(subtitle, sizeof subtitle,
                "%zu episode%s, %zu steps at %.0f Hz%s; field %.2f x %.2f m; trace format "
                "version %d",
                trace.episodes.size(), trace.episodes.size() == 1 ? "" : "s", steps,
                1.0 / trace.world.dt_s,
                trace.seed.is_null() ? "" : (", seed " + trace.seed.dump()).c_str(),
                trace.world.field_width_m, trace.world.field_height_m, trace.version);
  json source = json::object();
  if (!spec.is_null()) source["controller"] = spec;
  if (!trace.scenario.is_null()) source["scenario"] = trace.scenario;
  source["episode"] = sim::to_json(trace.episode);
  source["world"] = sim::to_json(trace.world);
  if (!trace.seed.is_null()) source["seed"] = trace.seed;

  const sim::world_def& w = trace.world;
  const json world = {{"field_width_m", w.field_width_m},
                      {"field_height_m", w.field_height_m},
                      {"corner_size_m", w.corner_size_m},
                      {"goal_width_m", w.goal_width_m},
                      {"robot_size_m", w.robot_size_m},
                      {"ball_radius_m", w.ball_radius_m},
                      {"close_wall_m", trace.episode.metrics.close_wall_m}};
  std::string data = "{\"format\":\"gnp-replay\",\"version\":1,";
  data += "\"title\":" + json(title).dump() + ",";
  data += "\"subtitle\":" + json(std::string(subtitle)).dump() + ",";
  data += "\"source\":" + json(dump_pretty(source)).dump() + ",";
  data += "\"dt_s\":" + json(w.dt_s).dump() + ",";
  data += "\"world\":" + world.dump() + ",";
  data += "\"graph\":" + (graph ? graph_json(*graph).dump() : std::string("null")) + ",";
  data += "\"episodes\":[";
  for (std::size_t i = 0; i < trace.episodes.size(); ++i) {
    if (i > 0) data += ',';
    append_episode(data, trace.episodes[i], graph.has_value() && any_nodes);
  }
  data += "]}";
  // Inside <script>, "</" could close the element; "<\/" is the same JSON string.
  for (std::size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3))
    data.replace(at, 2, "<\\/");

  return fill(page_template_file("replay.html"), {{"@@TITLE@@", escape_html(title)},
                                                  {"@@CSS@@", page_template_file("replay.css")},
                                                  {"@@JS@@", page_template_file("replay.js")},
                                                  {"@@DATA@@", data}});
}

void write_replay_html(const sim::trace_document& trace, const std::filesystem::path& out) {
  const std::string page = replay_html(trace);
  std::ofstream file(out, std::ios::binary | std::ios::trunc);
  if (!file) throw input_error(out.string(), "cannot write the replay page");
  file << page;
  file.flush();
  if (!file) throw input_error(out.string(), "cannot write the replay page");
}

}  // namespace gnp::replay

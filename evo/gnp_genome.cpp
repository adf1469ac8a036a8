#include "evo/gnp_genome.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gnp::evo {

const char* to_string(node_type t) noexcept {
  switch (t) {
    case node_type::start:
      return "start";
    case node_type::judgment:
      return "judgment";
    case node_type::processing:
      return "processing";
  }
  return "processing";
}

namespace {

std::uint64_t hash_double(double v, std::uint64_t h) noexcept {
  if (v == 0.0) v = 0.0;
  return fnv1a(&v, sizeof v, h);
}

std::string node_path(std::size_t i) {
  return join_path("nodes", i);
}
std::string sub_path(std::size_t i, std::size_t s) {
  return join_path(join_path(node_path(i), "subs"), s);
}

}  // namespace

std::uint64_t genome_hash(const gnp_genome& g) noexcept {
  std::uint64_t h = fnv1a(nullptr, 0);
  const std::uint64_t n = g.nodes.size();
  h = fnv1a(&n, sizeof n, h);
  for (const auto& node : g.nodes) {
    const auto type = static_cast<std::uint8_t>(node.type);
    h = fnv1a(&type, sizeof type, h);
    h = fnv1a(&node.time_delay, sizeof node.time_delay, h);
    const std::uint64_t subs = node.subs.size();
    h = fnv1a(&subs, sizeof subs, h);
    for (const auto& s : node.subs) {
      const std::uint64_t len = s.function.size();
      h = fnv1a(&len, sizeof len, h);
      h = fnv1a(s.function.data(), s.function.size(), h);
      h = hash_double(s.param, h);
      h = hash_double(s.q, h);
      const std::uint64_t c = s.connections.size();
      h = fnv1a(&c, sizeof c, h);
      h = fnv1a(s.connections.data(), s.connections.size() * sizeof(std::uint32_t), h);
    }
  }
  return h;
}

void validate_structure(const gnp_genome& g) {
  const std::size_t n = g.nodes.size();
  if (n < 2)
    throw input_error("nodes",
                      "needs a start node and at least one more node, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    const gnp_node& node = g.nodes[i];
    if ((i == 0) != (node.type == node_type::start))
      throw input_error(
          join_path(node_path(i), "type"),
          i == 0 ? "node 0 must be the start node, got " + std::string(to_string(node.type))
                 : "only node 0 may be a start node");
    if (node.subs.empty())
      throw input_error(join_path(node_path(i), "subs"), "needs at least one sub-node");
    if (node.type == node_type::start && node.subs.size() != 1)
      throw input_error(join_path(node_path(i), "subs"), "the start node has exactly one sub-node");
    for (std::size_t s = 0; s < node.subs.size(); ++s) {
      const sub_node& sub = node.subs[s];
      const std::string path = sub_path(i, s);
      if (node.type != node_type::start && sub.function.empty())
        throw input_error(join_path(path, "function"), "must name a node function");
      if (!(sub.param >= 0.0 && sub.param <= 1.0))
        throw input_error(join_path(path, "param"),
                          "must be in [0, 1], got " + std::to_string(sub.param));
      if (!std::isfinite(sub.q)) throw input_error(join_path(path, "q"), "must be finite");
      const std::size_t c = sub.connections.size();
      if (node.type == node_type::judgment && c < 2)
        throw input_error(join_path(path, "connections"),
                          "a judgment needs at least 2 branches, got " + std::to_string(c));
      if (node.type != node_type::judgment && c != 1)
        throw input_error(join_path(path, "connections"),
                          std::string("a ") + to_string(node.type) +
                              " node has exactly 1 connection, got " + std::to_string(c));
      for (std::size_t k = 0; k < c; ++k) {
        const std::uint32_t to = sub.connections[k];
        const std::string where = join_path(join_path(path, "connections"), k);
        if (to == i) throw input_error(where, "a node may not connect to itself");
        if (to == 0 || to >= n)
          throw input_error(where, "must be a node in [1, " + std::to_string(n - 1) + "], got " +
                                       std::to_string(to));
      }
    }
  }
}

void to_json(nlohmann::json& j, const gnp_genome& g) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& node : g.nodes) {
    nlohmann::json subs = nlohmann::json::array();
    for (const auto& s : node.subs)
      subs.push_back({{"function", s.function},
                      {"param", s.param},
                      {"q", s.q},
                      {"connections", s.connections}});
    nodes.push_back(
        {{"type", to_string(node.type)}, {"time_delay", node.time_delay}, {"subs", subs}});
  }
  j = {{"nodes", nodes}};
}

namespace {

const nlohmann::json& field(const nlohmann::json& obj, const char* key, const std::string& path) {
  if (!obj.is_object()) throw input_error(path, "must be an object");
  const auto it = obj.find(key);
  if (it == obj.end()) throw input_error(join_path(path, key), "is missing");
  return *it;
}

double number(const nlohmann::json& v, const std::string& path) {
  if (!v.is_number()) throw input_error(path, "must be a number, got " + v.dump());
  return v.get<double>();
}

std::uint32_t index(const nlohmann::json& v, const std::string& path) {
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
    throw input_error(path, "must be a non-negative integer, got " + v.dump());
  const auto x = v.get<unsigned long long>();
  if (x > 0xffffffffULL) throw input_error(path, "is too large: " + v.dump());
  return static_cast<std::uint32_t>(x);
}

}  // namespace

void from_json(const nlohmann::json& j, gnp_genome& g) {
  const nlohmann::json& nodes = field(j, "nodes", "");
  if (!nodes.is_array()) throw input_error("nodes", "must be an array");
  gnp_genome out;
  out.nodes.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string path = node_path(i);
    const nlohmann::json& jn = nodes[i];
    gnp_node& node = out.nodes[i];
    const nlohmann::json& type = field(jn, "type", path);
    if (type == "start")
      node.type = node_type::start;
    else if (type == "judgment")
      node.type = node_type::judgment;
    else if (type == "processing")
      node.type = node_type::processing;
    else
      throw input_error(join_path(path, "type"),
                        "must be start, judgment or processing, got " + type.dump());
    node.time_delay = index(field(jn, "time_delay", path), join_path(path, "time_delay"));
    const nlohmann::json& subs = field(jn, "subs", path);
    if (!subs.is_array()) throw input_error(join_path(path, "subs"), "must be an array");
    node.subs.resize(subs.size());
    for (std::size_t s = 0; s < subs.size(); ++s) {
      const std::string sp = sub_path(i, s);
      sub_node& sub = node.subs[s];
      const nlohmann::json& fn = field(subs[s], "function", sp);
      if (!fn.is_string()) throw input_error(join_path(sp, "function"), "must be a string");
      sub.function = fn.get<std::string>();
      sub.param = number(field(subs[s], "param", sp), join_path(sp, "param"));
      sub.q = number(field(subs[s], "q", sp), join_path(sp, "q"));
      const nlohmann::json& conns = field(subs[s], "connections", sp);
      if (!conns.is_array()) throw input_error(join_path(sp, "connections"), "must be an array");
      for (std::size_t k = 0; k < conns.size(); ++k)
        sub.connections.push_back(index(conns[k], join_path(join_path(sp, "connections"), k)));
    }
  }
  validate_structure(out);
  g = std::move(out);
}

}  // namespace gnp::evo

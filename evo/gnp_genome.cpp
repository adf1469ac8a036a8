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

std::string node_path(std::size_t i) {
  return join_path("nodes", i);
}
std::string sub_path(std::size_t i, std::size_t s) {
  return join_path(join_path(node_path(i), "subs"), s);
}

}  // namespace

std::uint64_t genome_hash(const gnp_genome& g) noexcept {
  word_hash h;
  h.add(g.nodes.size());
  for (const auto& node : g.nodes) {
    h.add((static_cast<std::uint64_t>(node.type) << 32) | node.time_delay);
    h.add(node.subs.size());
    for (const auto& s : node.subs) {
      h.add_bytes(s.function.data(), s.function.size());
      h.add_double(s.param);
      h.add_double(s.q);
      h.add_bytes(s.connections.data(), s.connections.size() * sizeof(std::uint32_t));
    }
  }
  return h.value();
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
  // Built bottom-up with moves: nlohmann's initializer lists copy their lvalue elements.
  nlohmann::json nodes = nlohmann::json::array();
  nodes.get_ref<nlohmann::json::array_t&>().reserve(g.nodes.size());
  for (const auto& node : g.nodes) {
    nlohmann::json subs = nlohmann::json::array();
    for (const auto& s : node.subs) {
      nlohmann::json sub = nlohmann::json::array();
      auto& a = sub.get_ref<nlohmann::json::array_t&>();
      a.reserve(4);
      a.emplace_back(s.function);
      a.emplace_back(s.param);
      a.emplace_back(s.q);
      a.emplace_back(s.connections);
      subs.push_back(std::move(sub));
    }
    nlohmann::json jn = nlohmann::json::array();
    auto& a = jn.get_ref<nlohmann::json::array_t&>();
    a.reserve(3);
    a.emplace_back(to_string(node.type));
    a.emplace_back(node.time_delay);
    a.push_back(std::move(subs));
    nodes.push_back(std::move(jn));
  }
  j = nlohmann::json::object();
  j["nodes"] = std::move(nodes);
}

namespace {

// The document of to_json above, written in either format.
template <class W>
void write_genome(W& w, const gnp_genome& g) {
  w.begin_object(1);
  w.key("nodes");
  w.begin_array(g.nodes.size());
  for (const auto& node : g.nodes) {
    w.begin_array(3);
    w.string(to_string(node.type));
    w.number(node.time_delay);
    w.begin_array(node.subs.size());
    for (const auto& s : node.subs) {
      w.begin_array(4);
      w.string(s.function);
      w.number(s.param);
      w.number(s.q);
      w.begin_array(s.connections.size());
      for (const std::uint32_t c : s.connections)
        w.number(c);
      w.end_array();
      w.end_array();
    }
    w.end_array();
    w.end_array();
  }
  w.end_array();
  w.end_object();
}

}  // namespace

void write_json(json_writer& w, const gnp_genome& g) {
  write_genome(w, g);
}

void write_cbor(cbor_writer& w, const gnp_genome& g) {
  write_genome(w, g);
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

node_type parse_type(const nlohmann::json& type, const std::string& path) {
  if (type == "start") return node_type::start;
  if (type == "judgment") return node_type::judgment;
  if (type == "processing") return node_type::processing;
  throw input_error(path, "must be start, judgment or processing, got " + type.dump());
}

// The fields of a sub-node, whichever form they came in.
sub_node parse_sub(const nlohmann::json& function, const nlohmann::json& param,
                   const nlohmann::json& q, const nlohmann::json& conns, const std::string& path) {
  sub_node sub;
  if (!function.is_string()) throw input_error(join_path(path, "function"), "must be a string");
  sub.function = function.get<std::string>();
  sub.param = number(param, join_path(path, "param"));
  sub.q = number(q, join_path(path, "q"));
  const std::string cp = join_path(path, "connections");
  if (!conns.is_array()) throw input_error(cp, "must be an array");
  sub.connections.reserve(conns.size());
  for (std::size_t k = 0; k < conns.size(); ++k)
    sub.connections.push_back(index(conns[k], join_path(cp, k)));
  return sub;
}

sub_node parse_sub(const nlohmann::json& js, const std::string& path) {
  if (js.is_array()) {
    if (js.size() != 4)
      throw input_error(path, "must be [function, param, q, connections], got " +
                                  std::to_string(js.size()) + " elements");
    return parse_sub(js[0], js[1], js[2], js[3], path);
  }
  return parse_sub(field(js, "function", path), field(js, "param", path), field(js, "q", path),
                   field(js, "connections", path), path);
}

gnp_node parse_node(const nlohmann::json& jn, const std::string& path) {
  const nlohmann::json* type = nullptr;
  const nlohmann::json* delay = nullptr;
  const nlohmann::json* subs = nullptr;
  if (jn.is_array()) {
    if (jn.size() != 3)
      throw input_error(
          path, "must be [type, time_delay, subs], got " + std::to_string(jn.size()) + " elements");
    type = &jn[0];
    delay = &jn[1];
    subs = &jn[2];
  } else {
    if (!jn.is_object())
      throw input_error(path, "must be an array [type, time_delay, subs], got " + jn.dump());
    type = &field(jn, "type", path);
    delay = &field(jn, "time_delay", path);
    subs = &field(jn, "subs", path);
  }
  gnp_node node;
  node.type = parse_type(*type, join_path(path, "type"));
  node.time_delay = index(*delay, join_path(path, "time_delay"));
  const std::string sp = join_path(path, "subs");
  if (!subs->is_array()) throw input_error(sp, "must be an array");
  node.subs.reserve(subs->size());
  for (std::size_t s = 0; s < subs->size(); ++s)
    node.subs.push_back(parse_sub((*subs)[s], join_path(sp, s)));
  return node;
}

}  // namespace

void from_json(const nlohmann::json& j, gnp_genome& g) {
  const nlohmann::json& nodes = field(j, "nodes", "");
  if (!nodes.is_array()) throw input_error("nodes", "must be an array");
  gnp_genome out;
  out.nodes.reserve(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    out.nodes.push_back(parse_node(nodes[i], node_path(i)));
  validate_structure(out);
  g = std::move(out);
}

}  // namespace gnp::evo

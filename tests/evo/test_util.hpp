#pragma once
// Small spaces and hand-made genomes shared by the evo tests.

#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evo/gnp_space.hpp"

namespace gnp::evo::test {

/// A space from a JSON text of genome.params.
inline gnp_space space_from(const char* text) {
  return gnp_space(nlohmann::json::parse(text));
}

inline sub_node sub(std::string function, std::vector<std::uint32_t> connections, double q = 0.0,
                    double param = 0.5) {
  return sub_node{std::move(function), param, q, std::move(connections)};
}

inline gnp_node node(node_type t, std::uint32_t delay, std::vector<sub_node> subs) {
  return gnp_node{t, delay, std::move(subs)};
}

inline gnp_node start(std::uint32_t to) {
  return node(node_type::start, 0, {sub("start", {to})});
}

}  // namespace gnp::evo::test

#pragma once
// The GNP genome: a directed graph of nodes, evolved by the `gnp` genome kind.
//
// Node 0 is the start node; every other node is a judgment node (it measures something and
// branches) or a processing node (it acts, then continues to its one successor). Each node holds
// one or more sub-nodes: plain GNP uses one, GNP-RL several alternatives (functions or
// parameters) among which the executor chooses epsilon-greedily by their Q-values. A sub-node
// carries
//   function     the name of an entry of the space's node library (see gnp_space.hpp);
//   param        a gene in [0, 1] whose meaning is the function's (node_function.hpp);
//   q            its GNP-RL Q-value, learned online, stored and inherited with the genome;
//   connections  successor node indices: one per branch (judgment), one (processing, start).
// The start node has one sub-node with function "start" and one connection.
//
// Structural rules (checked by `validate_structure`, and so by `from_json`): node 0 and only
// node 0 is a start node; every node has at least one sub-node; judgment sub-nodes have at least
// two connections, processing and start sub-nodes exactly one; every connection names a node in
// [1, size) other than its own node (no self-loops, never back to the start); params are in
// [0, 1] and Q-values finite. Whether a function name exists and its branch count matches is a
// question for the node library: `gnp_space::validate`.
//
// JSON. A checkpoint holds hundreds of genomes, so nodes and sub-nodes are positional arrays
// rather than objects with keys (half the bytes, a fraction of the time to write and read):
//   {"nodes": [[type, time_delay, [[function, param, q, [connections...]], ...]], ...]}
// for example ["judgment", 1, [["ball-angle", 0.41, 0.8, [7, 3, 12, 9, 2]]]], with type
// "start", "judgment" or "processing". `from_json` also reads the earlier keyed form
//   {"nodes": [{"type": t, "time_delay": d,
//               "subs": [{"function": f, "param": p, "q": q, "connections": [...]}]}]}
// so older files still load; errors name the field by its meaning in either form
// (`nodes[3].subs[0].param`). Doubles are written in nlohmann's round-trip form and read back
// exactly.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/cbor_writer.hpp"
#include "core/genome.hpp"
#include "core/json_io.hpp"

namespace gnp::evo {

class gnp_space;

enum class node_type : std::uint8_t { start, judgment, processing };

/// "start", "judgment" or "processing".
const char* to_string(node_type t) noexcept;

struct sub_node {
  std::string function;
  double param = 0.5;
  double q = 0.0;
  std::vector<std::uint32_t> connections;

  friend bool operator==(const sub_node&, const sub_node&) = default;
};

struct gnp_node {
  node_type type = node_type::processing;
  /// Time units the node costs when executed (see gnp_program.hpp).
  std::uint32_t time_delay = 0;
  std::vector<sub_node> subs;

  friend bool operator==(const gnp_node&, const gnp_node&) = default;
};

struct gnp_genome {
  using space_type = gnp_space;
  static constexpr const char* kind_name = "gnp";

  std::vector<gnp_node> nodes;

  std::size_t size() const noexcept { return nodes.size(); }
  friend bool operator==(const gnp_genome&, const gnp_genome&) = default;
};

/// FNV-1a over every gene (types, delays, functions, params, Q-values, connections); -0.0 and
/// 0.0 hash the same.
std::uint64_t genome_hash(const gnp_genome& g) noexcept;

/// Throws gnp::input_error naming the offending field (`nodes[3].subs[0].connections[1]`) when
/// `g` breaks a structural rule above.
void validate_structure(const gnp_genome& g);

void to_json(nlohmann::json& j, const gnp_genome& g);
/// The bytes of `nlohmann::json(g).dump()`, written without building the document (checkpoints).
void write_json(json_writer& w, const gnp_genome& g);
/// The bytes of `to_cbor(nlohmann::json(g))`, without the document (checkpoints).
void write_cbor(cbor_writer& w, const gnp_genome& g);
/// Parses either form above, and validates the structure; throws gnp::input_error naming the field.
void from_json(const nlohmann::json& j, gnp_genome& g);

}  // namespace gnp::evo

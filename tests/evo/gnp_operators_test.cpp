#include "evo/gnp_operators.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "tests/evo/test_util.hpp"

namespace gnp::evo {
namespace {

using namespace test;

// Stored once from this implementation. A change of these values changes every run's results
// and must be a deliberate, reviewed change.
constexpr std::uint64_t k_golden_crossover = 2550551942891490380ULL;
constexpr std::uint64_t k_golden_mutation = 9747292100619077736ULL;
constexpr std::uint64_t k_golden_connection_move = 1439608540281951409ULL;
constexpr std::uint64_t k_golden_function_move = 5914063062242979207ULL;
constexpr std::uint64_t k_golden_gene_move = 17430359078270048783ULL;

// FNV-1a over a genome's content as the stored values were taken with, written out here so that
// they check the operators alone, whatever genome_hash becomes.
std::uint64_t fnv(const void* data, std::size_t size, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t content_hash(const gnp_genome& g) {
  auto number = [](double v, std::uint64_t h) {
    if (v == 0.0) v = 0.0;
    return fnv(&v, sizeof v, h);
  };
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const std::uint64_t n = g.nodes.size();
  h = fnv(&n, sizeof n, h);
  for (const auto& node : g.nodes) {
    const auto type = static_cast<std::uint8_t>(node.type);
    h = fnv(&type, sizeof type, h);
    h = fnv(&node.time_delay, sizeof node.time_delay, h);
    const std::uint64_t subs = node.subs.size();
    h = fnv(&subs, sizeof subs, h);
    for (const auto& s : node.subs) {
      const std::uint64_t len = s.function.size();
      h = fnv(&len, sizeof len, h);
      h = fnv(s.function.data(), s.function.size(), h);
      h = number(s.param, h);
      h = number(s.q, h);
      const std::uint64_t c = s.connections.size();
      h = fnv(&c, sizeof c, h);
      h = fnv(s.connections.data(), s.connections.size() * sizeof(std::uint32_t), h);
    }
  }
  return h;
}

const gnp_space& space() {
  static const gnp_space s(
      nlohmann::json::parse(R"({"sub_nodes": 2, "learner": {"initial_q": 0.0}})"));
  return s;
}

gnp_genome parent(std::uint64_t seed) {
  rng r(seed);
  gnp_genome g = space().random(r);
  // Give every sub-node a distinct Q-value, as if learned.
  double q = 0.0;
  for (auto& n : g.nodes)
    for (auto& s : n.subs)
      s.q = (q += 0.125);
  return g;
}

std::size_t differing_genes(const gnp_genome& a, const gnp_genome& b) {
  std::size_t d = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t s = 0; s < a.nodes[i].subs.size(); ++s) {
      const auto& x = a.nodes[i].subs[s];
      const auto& y = b.nodes[i].subs[s];
      d += x.function != y.function;
      d += x.param != y.param;
      const std::size_t c = std::min(x.connections.size(), y.connections.size());
      for (std::size_t k = 0; k < c; ++k)
        d += x.connections[k] != y.connections[k];
    }
  return d;
}

TEST(GnpOperators, CrossoverStability) {
  const node_crossover op(space(), 0.1);
  const gnp_genome a = parent(1), b = parent(2);
  rng r(2024);
  auto [c1, c2] = op.apply(a, b, r);
  EXPECT_NO_THROW(space().validate(c1));
  EXPECT_NO_THROW(space().validate(c2));
  std::size_t from_b = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Node-wise: each child's node is one parent's node, whole; the other child has the other.
    const bool swapped = c1.nodes[i] == b.nodes[i];
    EXPECT_TRUE(swapped || c1.nodes[i] == a.nodes[i]);
    EXPECT_EQ(c2.nodes[i], swapped ? a.nodes[i] : b.nodes[i]);
    from_b += swapped && !(a.nodes[i] == b.nodes[i]);
  }
  EXPECT_GT(from_b, 0u);
  EXPECT_LT(from_b, a.size() / 2);
  EXPECT_EQ(content_hash(c1) ^ (content_hash(c2) * 31), k_golden_crossover);
}

TEST(GnpOperators, CrossoverWithPcOneSwapsEverything) {
  const node_crossover op(space(), 1.0);
  const gnp_genome a = parent(1), b = parent(2);
  rng r(1);
  auto [c1, c2] = op.apply(a, b, r);
  EXPECT_EQ(c1, b);
  EXPECT_EQ(c2, a);
}

TEST(GnpOperators, MutationStability) {
  const gnp_mutation op(space(), {0.02, 0.02, 0.02, 0.1});
  gnp_genome g = parent(3);
  const gnp_genome before = g;
  rng r(11);
  op.apply(g, r);
  EXPECT_NO_THROW(space().validate(g));
  EXPECT_GT(differing_genes(before, g), 0u);
  EXPECT_EQ(content_hash(g), k_golden_mutation);
}

TEST(GnpOperators, MutationKeepsGenomesValidAndResetsMutatedQValues) {
  const gnp_mutation op(space(), {0.2, 0.2, 0.2, 0.3});
  gnp_genome g = parent(4);
  for (int round = 0; round < 50; ++round) {
    const gnp_genome before = g;
    rng r(100 + round);
    op.apply(g, r);
    ASSERT_NO_THROW(space().validate(g));
    for (std::size_t i = 1; i < g.size(); ++i)
      for (std::size_t s = 0; s < g.nodes[i].subs.size(); ++s) {
        EXPECT_EQ(g.nodes[i].type, before.nodes[i].type);
        if (g.nodes[i].subs[s].function != before.nodes[i].subs[s].function)
          EXPECT_EQ(g.nodes[i].subs[s].q, 0.0);
        else
          EXPECT_EQ(g.nodes[i].subs[s].q, before.nodes[i].subs[s].q);
      }
  }
}

TEST(GnpOperators, ZeroRatesChangeNothing) {
  const gnp_mutation op(space(), {0.0, 0.0, 0.0, 0.1});
  gnp_genome g = parent(5);
  rng r(1);
  op.apply(g, r);
  EXPECT_EQ(g, parent(5));
}

std::uint64_t move_once(single_gene_move::kind k, std::uint64_t seed, std::size_t* changed,
                        bool* functions_only) {
  const single_gene_move op(space(), k, 0.1);
  gnp_genome g = parent(6);
  const gnp_genome before = g;
  rng r(seed);
  op.apply(g, r);
  EXPECT_NO_THROW(space().validate(g));
  *changed = differing_genes(before, g);
  *functions_only = true;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t s = 0; s < g.nodes[i].subs.size(); ++s)
      if (g.nodes[i].subs[s].connections != before.nodes[i].subs[s].connections &&
          g.nodes[i].subs[s].function == before.nodes[i].subs[s].function)
        *functions_only = false;
  return content_hash(g);
}

TEST(GnpOperators, SingleConnectionMoveStability) {
  std::size_t changed = 0;
  bool functions_only = false;
  EXPECT_EQ(move_once(single_gene_move::kind::connection, 21, &changed, &functions_only),
            k_golden_connection_move);
  EXPECT_EQ(changed, 1u);
  EXPECT_FALSE(functions_only);
}

TEST(GnpOperators, SingleFunctionMoveStability) {
  std::size_t changed = 0;
  bool functions_only = false;
  EXPECT_EQ(move_once(single_gene_move::kind::function, 22, &changed, &functions_only),
            k_golden_function_move);
  EXPECT_TRUE(functions_only);
  EXPECT_GE(changed, 1u);
}

TEST(GnpOperators, SingleGeneMoveStability) {
  std::size_t changed = 0;
  bool functions_only = false;
  EXPECT_EQ(move_once(single_gene_move::kind::any, 23, &changed, &functions_only),
            k_golden_gene_move);
  EXPECT_GE(changed, 1u);
}

TEST(GnpOperators, SingleMovesAlwaysChangeExactlyOneGeneKind) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    std::size_t changed = 0;
    bool functions_only = false;
    move_once(single_gene_move::kind::connection, seed, &changed, &functions_only);
    EXPECT_EQ(changed, 1u) << seed;
    move_once(single_gene_move::kind::any, seed, &changed, &functions_only);
    EXPECT_GE(changed, 1u) << seed;
  }
}

// Nodes whose genes differ between a and b.
std::vector<std::uint32_t> changed_nodes(const gnp_genome& a, const gnp_genome& b) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < a.size(); ++i)
    if (!(a.nodes[i] == b.nodes[i])) out.push_back(i);
  return out;
}

TEST(GnpOperators, MovesWithinUsedNodesChangeOnlyThoseNodes) {
  const std::vector<std::uint32_t> used = {0, 3, 7};
  std::set<std::uint32_t> moved;
  for (const auto k : {single_gene_move::kind::connection, single_gene_move::kind::function,
                       single_gene_move::kind::structure, single_gene_move::kind::any}) {
    const single_gene_move op(space(), k, 0.1);
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      gnp_genome g = parent(6);
      const gnp_genome before = g;
      rng r(seed);
      op.apply_within(g, r, used);
      EXPECT_NO_THROW(space().validate(g));
      const auto nodes = changed_nodes(before, g);
      ASSERT_LE(nodes.size(), 1u) << seed;
      for (const auto i : nodes) {
        EXPECT_TRUE(i == 0 || i == 3 || i == 7) << "node " << i << ", seed " << seed;
        moved.insert(i);
      }
    }
  }
  // Every used node is reachable by a move (the start node through its connection).
  EXPECT_EQ(moved, (std::set<std::uint32_t>{0, 3, 7}));
}

TEST(GnpOperators, MovesWithinNoRecordAreTheUnconfinedMoves) {
  const single_gene_move op(space(), single_gene_move::kind::any, 0.1);
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    gnp_genome a = parent(6), b = parent(6);
    rng ra(seed), rb(seed);
    op.apply(a, ra);
    op.apply_within(b, rb, {});
    EXPECT_EQ(a, b) << seed;
  }
  // Units outside the genome are ignored; with none left there is nothing to move.
  gnp_genome g = parent(6);
  rng r(1);
  op.apply_within(g, r, {100000});
  EXPECT_EQ(g, parent(6));
}

TEST(GnpOperators, AreRegisteredForTheGnpKind) {
  const gnp_space& s = space();
  EXPECT_NO_THROW(crossover_registry<gnp_genome>().create("gnp-crossover", "x", s));
  for (const char* id : {"gnp-mutation", "connection-mutation", "function-mutation",
                         "single-connection", "single-function", "single-gene"})
    EXPECT_NO_THROW(mutation_registry<gnp_genome>().create(id, "m", s)) << id;
}

}  // namespace
}  // namespace gnp::evo

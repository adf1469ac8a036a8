#include "evo/graph_export.hpp"

#include <gtest/gtest.h>

#include "tests/evo/test_util.hpp"

namespace gnp::evo {
namespace {

using namespace test;

gnp_genome graph() {
  gnp_genome g;
  g.nodes = {start(1), node(node_type::judgment, 1, {sub("ball-distance", {2, 3, 2})}),
             node(node_type::processing, 5, {sub("forward-fast", {1})}),
             node(node_type::processing, 5, {sub("stop", {1})}),
             node(node_type::processing, 5, {sub("reverse", {2})})};
  return g;
}

TEST(GraphExport, ReachabilityFollowsConnections) {
  EXPECT_EQ(reachable_nodes(graph()), (std::vector<bool>{true, true, true, true, false}));
}

TEST(GraphExport, JsonListsUnusedNodes) {
  const auto j = structure_json(graph());
  EXPECT_EQ(j.at("unreachable"), nlohmann::json::array({4}));
  EXPECT_EQ(j.at("unused"), nlohmann::json::array({4}));
  EXPECT_EQ(j.at("counts").at("judgment"), 1);
  EXPECT_EQ(j.at("counts").at("processing"), 3);
  const visit_counts v{{1, 10, 9, 0, 0}, {1, 10, 9, 0, 0}};
  const auto jv = structure_json(graph(), &v);
  EXPECT_EQ(jv.at("unused"), nlohmann::json::array({3, 4}));
  EXPECT_EQ(jv.at("nodes")[2].at("visits"), 9);
  EXPECT_EQ(jv.at("nodes")[1].at("subs")[0].at("connections"), nlohmann::json::array({2, 3, 2}));
}

TEST(GraphExport, DotHasEveryNodeAndEdge) {
  const visit_counts v{{1, 10, 9, 0, 0}, {1, 10, 9, 0, 0}};
  const std::string dot = to_dot(graph(), &v);
  EXPECT_EQ(dot.rfind("digraph gnp {", 0), 0u);
  EXPECT_NE(dot.find("n1 [shape=diamond, label=\"1: ball-distance p=0.5 (10)\\nvisits 10\"]"),
            std::string::npos);
  EXPECT_NE(dot.find("n1 -> n3 [label=\"1\"];"), std::string::npos);
  EXPECT_NE(dot.find("n2 -> n1;"), std::string::npos);
  EXPECT_NE(dot.find("n3 [shape=box, label=\"3: stop p=0.5 (0)\\nvisits 0\", style=dashed"),
            std::string::npos);
  std::size_t edges = 0;
  for (std::size_t p = dot.find("->"); p != std::string::npos; p = dot.find("->", p + 1))
    ++edges;
  EXPECT_EQ(edges, 1u + 3u + 1u + 1u + 1u);
}

}  // namespace
}  // namespace gnp::evo

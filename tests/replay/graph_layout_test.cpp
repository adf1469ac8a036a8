#include "replay/graph_layout.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "evo/graph_export.hpp"
#include "tests/replay/test_util.hpp"

namespace gnp::replay {
namespace {

using nlohmann::json;

double centre_x(const graph_node_box& b) {
  return b.x + 0.5 * b.w;
}

TEST(GraphLayout, LabelsAreTheDotLabels) {
  evo::gnp_genome g = test::steering();
  // A node of two sub-nodes gets one line per sub-node and its Q-values, as in to_dot.
  g.nodes[2].subs.push_back(evo::test::sub("stop", {1}, 0.25, 0.5));
  const graph_drawing d = layout_graph(evo::structure_json(g), "graph");
  const std::string dot = evo::to_dot(g);
  ASSERT_EQ(d.nodes.size(), g.size());
  for (const auto& n : d.nodes) {
    std::string joined;
    for (std::size_t k = 0; k < n.lines.size(); ++k)
      joined += (k > 0 ? "\\n" : "") + n.lines[k];
    EXPECT_NE(dot.find("label=\"" + joined + "\""), std::string::npos) << joined << "\n" << dot;
  }
  EXPECT_EQ(d.nodes[0].lines, std::vector<std::string>{"0: start"});
  EXPECT_EQ(d.nodes[2].lines,
            (std::vector<std::string>{"2: forward-fast p=0.5 q=0", "stop p=0.5 q=0.25"}));
  EXPECT_EQ(d.nodes[1].type, "judgment");
  EXPECT_EQ(d.nodes[5].type, "processing");
}

TEST(GraphLayout, LayersRunLeftToRightFromTheStart) {
  const graph_drawing d = layout_graph(evo::structure_json(test::steering()), "graph");
  const auto& n = d.nodes;
  // start | judgment 1 | actions 2, 3, 4 | unreachable 5.
  EXPECT_LT(centre_x(n[0]), centre_x(n[1]));
  EXPECT_LT(n[1].x + n[1].w, n[2].x);
  for (int i : {3, 4})
    EXPECT_DOUBLE_EQ(centre_x(n[i]), centre_x(n[2]));
  EXPECT_LT(n[2].x + n[2].w, n[5].x);
  // Nodes of a column do not overlap, and everything is inside the drawing.
  for (int a : {2, 3, 4})
    for (int b : {2, 3, 4})
      if (a < b) {
        EXPECT_TRUE(n[a].y + n[a].h <= n[b].y || n[b].y + n[b].h <= n[a].y) << a << b;
      }
  for (const auto& b : n) {
    EXPECT_GE(b.x, 0.0);
    EXPECT_GE(b.y, 0.0);
    EXPECT_LE(b.x + b.w, d.width);
    EXPECT_LE(b.y + b.h, d.height);
  }
  // One edge per connection; judgment branches are labelled by their index.
  ASSERT_EQ(d.edges.size(), 1u + 5u + 4u);
  int branches = 0;
  for (const auto& e : d.edges) {
    if (e.from == 1) {
      EXPECT_EQ(e.label, std::to_string(branches));
      ++branches;
      // Forward: from the judgment's right half to the target's left side.
      EXPECT_EQ(e.d.rfind("M", 0), 0u);
    } else {
      EXPECT_EQ(e.label, "");
    }
  }
  EXPECT_EQ(branches, 5);
}

TEST(GraphLayout, BackEdgesLoopUnderTheNodes) {
  const graph_drawing d = layout_graph(evo::structure_json(test::steering()), "graph");
  for (const auto& e : d.edges) {
    if (e.to != 1 || e.from < 2) continue;
    // "Mx,y Cx,drop ..." with drop below both nodes.
    double sx = 0, sy = 0, cx = 0, drop = 0;
    ASSERT_EQ(std::sscanf(e.d.c_str(), "M%lf,%lf C%lf,%lf", &sx, &sy, &cx, &drop), 4) << e.d;
    EXPECT_GT(drop, d.nodes[e.from].y + d.nodes[e.from].h);
    EXPECT_GT(drop, d.nodes[1].y + d.nodes[1].h);
    EXPECT_LE(0.75 * drop, d.height);
  }
}

TEST(GraphLayout, RefusesWhatIsNotAGnpGraph) {
  const json good = evo::structure_json(test::steering());
  auto error = [&](auto change) {
    json g = good;
    change(g);
    try {
      layout_graph(g, "controller.graph");
    } catch (const input_error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error([](json& g) { g["nodes"] = json::array(); }),
            "controller.graph.nodes: must be a non-empty array");
  EXPECT_EQ(error([](json& g) { g.erase("nodes"); }), "controller.graph: missing \"nodes\"");
  EXPECT_EQ(error([](json& g) { g["nodes"][0]["type"] = "judgment"; }),
            "controller.graph.nodes[0].type: node 0 must be the start node");
  EXPECT_EQ(error([](json& g) { g["nodes"][3]["type"] = "start"; }),
            "controller.graph.nodes[3].type: only node 0 is the start node");
  EXPECT_EQ(error([](json& g) { g["nodes"][2]["index"] = 7; }),
            "controller.graph.nodes[2].index: must be 2, got 7");
  EXPECT_EQ(error([](json& g) { g["nodes"][1]["subs"][0]["connections"][2] = 6; }),
            "controller.graph.nodes[1].subs[0].connections[2]: must be a node index below 6, "
            "got 6");
  EXPECT_EQ(error([](json& g) { g["nodes"][1]["subs"][0]["function"] = 1; }),
            "controller.graph.nodes[1].subs[0].function: must be a string");
  EXPECT_EQ(error([](json& g) { g["nodes"][4]["subs"] = json::array(); }),
            "controller.graph.nodes[4].subs: must be a non-empty array");
}

}  // namespace
}  // namespace gnp::replay

#include "evo/gnp_genome.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/evo/test_util.hpp"

namespace gnp::evo {
namespace {

using namespace test;

gnp_genome small() {
  gnp_genome g;
  g.nodes = {start(1), node(node_type::judgment, 1, {sub("ball_distance", {2, 3, 2})}),
             node(node_type::processing, 5, {sub("forward_fast", {1}, 0.25, 0.3)}),
             node(node_type::processing, 5, {sub("stop", {1}), sub("reverse", {2}, -1.5)})};
  return g;
}

std::string error_of(const nlohmann::json& j) {
  try {
    (void)j.get<gnp_genome>();
  } catch (const input_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(GnpGenome, JsonRoundTrip) {
  const gnp_genome g = small();
  const nlohmann::json j = g;
  const auto back = j.get<gnp_genome>();
  EXPECT_EQ(back, g);
  EXPECT_EQ(nlohmann::json(back).dump(), j.dump());
  EXPECT_EQ(j.at("nodes")[3].at("subs")[1].at("q"), -1.5);
  EXPECT_EQ(j.at("nodes")[0].at("type"), "start");
}

TEST(GnpGenome, HashIsStableAndContentSensitive) {
  const gnp_genome g = small();
  // Stored once from this implementation: the hash must not change between builds.
  EXPECT_EQ(genome_hash(g), 6723959478406002069ULL);
  gnp_genome h = g;
  EXPECT_EQ(genome_hash(h), genome_hash(g));
  h.nodes[2].subs[0].q = 0.5;
  EXPECT_NE(genome_hash(h), genome_hash(g));
  h = g;
  h.nodes[1].subs[0].connections[2] = 3;
  EXPECT_NE(genome_hash(h), genome_hash(g));
  h = g;
  h.nodes[3].subs[0].function = "stoq";
  EXPECT_NE(genome_hash(h), genome_hash(g));
  h = g;
  h.nodes[2].subs[0].q = 0.0;
  gnp_genome k = h;
  k.nodes[2].subs[0].q = -0.0;
  EXPECT_EQ(genome_hash(h), genome_hash(k));
}

TEST(GnpGenome, RejectsSelfLoops) {
  nlohmann::json j = small();
  j["nodes"][2]["subs"][0]["connections"][0] = 2;
  EXPECT_EQ(error_of(j), "nodes[2].subs[0].connections[0]: a node may not connect to itself");
}

TEST(GnpGenome, RejectsConnectionsOutOfRange) {
  nlohmann::json j = small();
  j["nodes"][1]["subs"][0]["connections"][1] = 4;
  EXPECT_NE(error_of(j).find("nodes[1].subs[0].connections[1]: must be a node in [1, 3]"),
            std::string::npos);
  j = small();
  j["nodes"][3]["subs"][1]["connections"][0] = 0;
  EXPECT_NE(error_of(j).find("nodes[3].subs[1].connections[0]"), std::string::npos);
  j = small();
  j["nodes"][3]["subs"][1]["connections"][0] = -1;
  EXPECT_NE(error_of(j).find("must be a non-negative integer"), std::string::npos);
}

TEST(GnpGenome, RejectsWrongBranchCountsForTheNodeType) {
  nlohmann::json j = small();
  j["nodes"][1]["subs"][0]["connections"] = {2};
  EXPECT_NE(error_of(j).find("nodes[1].subs[0].connections: a judgment needs at least 2"),
            std::string::npos);
  j = small();
  j["nodes"][2]["subs"][0]["connections"] = {1, 3};
  EXPECT_NE(error_of(j).find("nodes[2].subs[0].connections: a processing node has exactly 1"),
            std::string::npos);
}

TEST(GnpGenome, RejectsMalformedFields) {
  nlohmann::json j = small();
  j["nodes"][2]["type"] = "thinking";
  EXPECT_NE(error_of(j).find("nodes[2].type: must be start, judgment or processing"),
            std::string::npos);
  j = small();
  j["nodes"][2]["subs"][0].erase("param");
  EXPECT_EQ(error_of(j), "nodes[2].subs[0].param: is missing");
  j = small();
  j["nodes"][2]["subs"][0]["param"] = 1.5;
  EXPECT_NE(error_of(j).find("nodes[2].subs[0].param: must be in [0, 1]"), std::string::npos);
  j = small();
  j["nodes"][1]["type"] = "start";
  EXPECT_EQ(error_of(j), "nodes[1].type: only node 0 may be a start node");
  j = small();
  j["nodes"][3]["subs"] = nlohmann::json::array();
  EXPECT_EQ(error_of(j), "nodes[3].subs: needs at least one sub-node");
  EXPECT_EQ(error_of(nlohmann::json::array()), "must be an object");
  EXPECT_EQ(error_of(nlohmann::json::object()), "nodes: is missing");
}

}  // namespace
}  // namespace gnp::evo

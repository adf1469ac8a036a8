#include "evo/gnp_genome.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "core/checkpoint.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/rng.hpp"
#include "tests/evo/test_util.hpp"

namespace gnp::evo {
namespace {

using namespace test;

gnp_genome small() {
  gnp_genome g;
  g.nodes = {start(1), node(node_type::judgment, 1, {sub("ball-distance", {2, 3, 2})}),
             node(node_type::processing, 5, {sub("forward-fast", {1}, 0.25, 0.3)}),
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

// The compact form: node [type, time_delay, subs], sub-node [function, param, q, connections].
constexpr std::size_t k_type = 0, k_subs = 2;
constexpr std::size_t k_param = 1, k_q = 2, k_connections = 3;

nlohmann::json& sub_of(nlohmann::json& j, std::size_t n, std::size_t s) {
  return j["nodes"][n][k_subs][s];
}

// The keyed form written before the compact one, which from_json still reads.
nlohmann::json keyed(const gnp_genome& g) {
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
  return {{"nodes", nodes}};
}

TEST(GnpGenome, JsonRoundTrip) {
  const gnp_genome g = small();
  const nlohmann::json j = g;
  const auto back = j.get<gnp_genome>();
  EXPECT_EQ(back, g);
  EXPECT_EQ(nlohmann::json(back).dump(), j.dump());
  EXPECT_EQ(j.at("nodes")[3][k_subs][1][k_q], -1.5);
  EXPECT_EQ(j.at("nodes")[0][k_type], "start");
}

TEST(GnpGenome, CompactFormIsStable) {
  // Stored once: a change of the encoding must be a deliberate, visible diff.
  EXPECT_EQ(nlohmann::json(small()).dump(),
            R"({"nodes":[["start",0,[["start",0.5,0.0,[1]]]],)"
            R"(["judgment",1,[["ball-distance",0.5,0.0,[2,3,2]]]],)"
            R"(["processing",5,[["forward-fast",0.3,0.25,[1]]]],)"
            R"(["processing",5,[["stop",0.5,0.0,[1]],["reverse",0.5,-1.5,[2]]]]]})");
}

TEST(GnpGenome, StreamedTextEqualsTheDocument) {
  gnp_genome g = small();
  // Doubles whose shortest forms differ in length and notation.
  g.nodes[2].subs[0].q = -0.0;
  g.nodes[2].subs[0].param = 1.0 / 3.0;
  g.nodes[3].subs[0].q = 1e-300;
  g.nodes[3].subs[1].q = -123456789.125;
  g.nodes[3].subs[1].param = 5e-324;
  std::string text;
  json_writer w(text);
  write_json(w, g);
  EXPECT_EQ(text, nlohmann::json(g).dump());
  EXPECT_EQ(nlohmann::json::parse(text).get<gnp_genome>(), g);
  // And CBOR, the bytes of the document's encoding.
  std::string bytes;
  cbor_writer c(bytes);
  write_cbor(c, g);
  const std::vector<std::uint8_t> expected = nlohmann::json::to_cbor(nlohmann::json(g));
  EXPECT_EQ(bytes, std::string(expected.begin(), expected.end()));
}

TEST(GnpGenome, RandomGenomesRoundTripExactly) {
  const gnp_space sp = space_from(R"({"sub_nodes": 3, "learner": {"initial_q": 0.1}})");
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    rng r = rng::stream(seed, {tag("test")});
    gnp_genome g = sp.random(r);
    for (auto& node : g.nodes)
      for (auto& s : node.subs)
        s.q = r.uniform() * 200.0 - 100.0;
    std::string text;
    json_writer w(text);
    write_json(w, g);
    ASSERT_EQ(text, nlohmann::json(g).dump());
    const auto back = nlohmann::json::parse(text).get<gnp_genome>();
    ASSERT_EQ(back, g);
    ASSERT_EQ(genome_hash(back), genome_hash(g));
  }
}

TEST(GnpGenome, CheckpointTextEqualsTheDocument) {
  const gnp_space sp = space_from(R"({"sub_nodes": 2})");
  engine_state<gnp_genome> s;
  s.config = {{"genome", {{"id", "gnp"}}}};
  s.config_hash = "abc";
  s.population_size = 6;
  for (std::uint64_t i = 0; i < s.population_size; ++i) {
    rng r = rng::stream(3, {i, tag("test")});
    individual<gnp_genome> ind;
    ind.genome = sp.random(r);
    ind.genome.nodes[1].subs[1].q = r.normal();
    ind.id = i;
    ind.fitness = i == 0 ? std::numeric_limits<double>::quiet_NaN() : r.uniform();
    s.pop.push_back(std::move(ind));
  }
  s.best = s.pop[2];
  std::string text;
  append_checkpoint_text(text, s, 3, {{"elapsed_seconds", 2.0}});
  EXPECT_EQ(text, make_checkpoint(s, 3, {{"elapsed_seconds", 2.0}}).dump());
  engine_state<gnp_genome> back;
  back.population_size = s.population_size;
  restore_checkpoint(nlohmann::json::parse(text), back);
  for (std::size_t i = 0; i < s.pop.size(); ++i)
    EXPECT_EQ(back.pop[i].genome, s.pop[i].genome);
}

TEST(GnpGenome, ReadsTheEarlierKeyedForm) {
  const gnp_genome g = small();
  EXPECT_EQ(keyed(g).get<gnp_genome>(), g);
  nlohmann::json j = keyed(g);
  j["nodes"][2]["subs"][0].erase("param");
  EXPECT_EQ(error_of(j), "nodes[2].subs[0].param: is missing");
  j = keyed(g);
  j["nodes"][2]["subs"][0]["connections"][0] = 2;
  EXPECT_EQ(error_of(j), "nodes[2].subs[0].connections[0]: a node may not connect to itself");
  j = keyed(g);
  j["nodes"][2]["type"] = "thinking";
  EXPECT_NE(error_of(j).find("nodes[2].type: must be start, judgment or processing"),
            std::string::npos);
}

TEST(GnpGenome, HashIsStableAndContentSensitive) {
  const gnp_genome g = small();
  // Stored once from this implementation: the hash must not change between builds.
  EXPECT_EQ(genome_hash(g), 4764487364254032342ULL);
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
  sub_of(j, 2, 0)[k_connections][0] = 2;
  EXPECT_EQ(error_of(j), "nodes[2].subs[0].connections[0]: a node may not connect to itself");
}

TEST(GnpGenome, RejectsConnectionsOutOfRange) {
  nlohmann::json j = small();
  sub_of(j, 1, 0)[k_connections][1] = 4;
  EXPECT_NE(error_of(j).find("nodes[1].subs[0].connections[1]: must be a node in [1, 3]"),
            std::string::npos);
  j = small();
  sub_of(j, 3, 1)[k_connections][0] = 0;
  EXPECT_NE(error_of(j).find("nodes[3].subs[1].connections[0]"), std::string::npos);
  j = small();
  sub_of(j, 3, 1)[k_connections][0] = -1;
  EXPECT_NE(error_of(j).find("must be a non-negative integer"), std::string::npos);
}

TEST(GnpGenome, RejectsWrongBranchCountsForTheNodeType) {
  nlohmann::json j = small();
  sub_of(j, 1, 0)[k_connections] = {2};
  EXPECT_NE(error_of(j).find("nodes[1].subs[0].connections: a judgment needs at least 2"),
            std::string::npos);
  j = small();
  sub_of(j, 2, 0)[k_connections] = {1, 3};
  EXPECT_NE(error_of(j).find("nodes[2].subs[0].connections: a processing node has exactly 1"),
            std::string::npos);
}

TEST(GnpGenome, RejectsMalformedFields) {
  nlohmann::json j = small();
  j["nodes"][2][k_type] = "thinking";
  EXPECT_NE(error_of(j).find("nodes[2].type: must be start, judgment or processing"),
            std::string::npos);
  j = small();
  sub_of(j, 2, 0).erase(k_param);
  EXPECT_EQ(error_of(j),
            "nodes[2].subs[0]: must be [function, param, q, connections], got 3 "
            "elements");
  j = small();
  sub_of(j, 2, 0)[k_param] = 1.5;
  EXPECT_NE(error_of(j).find("nodes[2].subs[0].param: must be in [0, 1]"), std::string::npos);
  j = small();
  sub_of(j, 2, 0)[k_q] = "high";
  EXPECT_EQ(error_of(j), "nodes[2].subs[0].q: must be a number, got \"high\"");
  j = small();
  sub_of(j, 2, 0)[0] = 7;
  EXPECT_EQ(error_of(j), "nodes[2].subs[0].function: must be a string");
  j = small();
  j["nodes"][1][k_type] = "start";
  EXPECT_EQ(error_of(j), "nodes[1].type: only node 0 may be a start node");
  j = small();
  j["nodes"][3][k_subs] = nlohmann::json::array();
  EXPECT_EQ(error_of(j), "nodes[3].subs: needs at least one sub-node");
  j = small();
  j["nodes"][3].erase(1);
  EXPECT_EQ(error_of(j), "nodes[3]: must be [type, time_delay, subs], got 2 elements");
  j = small();
  j["nodes"][3] = 12;
  EXPECT_EQ(error_of(j), "nodes[3]: must be an array [type, time_delay, subs], got 12");
  EXPECT_EQ(error_of(nlohmann::json::array()), "must be an object");
  EXPECT_EQ(error_of(nlohmann::json::object()), "nodes: is missing");
}

}  // namespace
}  // namespace gnp::evo

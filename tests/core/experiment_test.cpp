#include "core/experiment.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp {
namespace {

nlohmann::json base() {
  return {{"population_size", 10},
          {"genome", {{"id", "real-vector"}, {"params", {{"dimension", 3}}}}},
          {"problem", "sphere"}};
}

std::string error_of(const nlohmann::json& config) {
  try {
    resolve_config(config);
  } catch (const input_error& e) {
    return e.what();
  }
  return "";
}

TEST(Experiment, ResolvesEveryDefault) {
  const auto r = resolve_config(base());
  EXPECT_EQ(r.at("seed"), 1);
  EXPECT_EQ(r.at("stop").at("generations"), 100);
  EXPECT_EQ(r.at("checkpoint").at("format"), "json");
  EXPECT_EQ(r.at("pipeline").size(), 5U);
  EXPECT_EQ(r.at("pipeline")[4].at("params").at("crossover").at("params").at("eta"), 15.0);
  EXPECT_EQ(resolve_config(r), r);  // resolving is idempotent
}

TEST(Experiment, BadConfigsNameTheField) {
  auto c = base();
  c["population_size"] = 0;
  EXPECT_EQ(error_of(c), "population_size: must be >= 2, got 0");
  c = base();
  c["pipeline"] = nlohmann::json::parse(
      R"([{"id":"evaluate"},{"id":"log"},{"id":"checkpoint"},{"id":"select"},
          {"id":"vary","params":{"crossover":"sbx","mutation":{"id":"gaussian","params":{"sigma":-1}}}}])");
  EXPECT_EQ(error_of(c), "pipeline[4].params.mutation.params.sigma: must be >= 0, got -1");
  c = base();
  c["problem"] = "spherez";
  EXPECT_EQ(error_of(c).rfind("problem.id: unknown problem (real-vector) 'spherez'; known:", 0),
            0U);
  c = base();
  c["stop"] = {{"generations", "ten"}};
  EXPECT_EQ(error_of(c), "stop.generations: must be an integer, got string \"ten\"");
  c = base();
  c["populaton_size"] = 10;
  EXPECT_EQ(error_of(c).rfind("populaton_size: unknown key", 0), 0U);
  c = base();
  c["genome"]["id"] = "tree";
  EXPECT_EQ(error_of(c).rfind("genome.id: unknown genome kind 'tree'", 0), 0U);
  c = base();
  c["pipeline"] = nlohmann::json::parse(R"([{"id":"evaluate"},{"id":"log"}])");
  EXPECT_EQ(error_of(c), "pipeline: must hold exactly one 'checkpoint' stage, holds 0");
  c = base();
  c["pipeline"] = nlohmann::json::parse(
      R"([{"id":"evaluate"},{"id":"checkpoint"},{"id":"select"},
          {"id":"vary","params":{"elites":4,"crossover_offspring":2,"crossover":"sbx","mutation":"gaussian"}}])");
  EXPECT_EQ(error_of(c),
            "pipeline[3].params.crossover_offspring: elites + crossover_offspring + "
            "mutation_offspring must equal population_size 10, got 6");
}

TEST(Experiment, TextThatIsNotUtf8IsRefusedAtItsField) {
  // Only a document decoded from CBOR can hold such a string (JSON text cannot).
  auto c = base();
  c["description"] = std::string("caf\xe9");
  EXPECT_EQ(error_of(c), "description: is not valid UTF-8 text");
  c = base();
  c["genome"]["params"][std::string("dim\x8e")] = 3;
  EXPECT_EQ(error_of(c), "genome.params: holds a key that is not valid UTF-8 text");
}

TEST(Experiment, MovesOnUsedGenesNeedAnEvaluationBeforeThemInTheSameGeneration) {
  // What an evaluation used is not in a checkpoint: a resume after a checkpoint between the
  // evaluation and the hill-climbing would move other genes.
  const char* vary = R"({"id":"vary","params":{"crossover":"sbx","mutation":"gaussian"}})";
  const auto pipeline = [&](const std::string& stages) {
    auto c = base();
    c["pipeline"] = nlohmann::json::parse("[" + stages + "," + vary + "]");
    return c;
  };
  const std::string climb = R"({"id":"hill-climb","params":{"move":"gaussian","genes":"used"}})";
  EXPECT_EQ(error_of(pipeline(R"({"id":"evaluate"},{"id":"checkpoint"},)" + climb +
                              R"(,{"id":"select"})")),
            "pipeline[2].params.genes: 'used' needs an evaluate stage before it with no "
            "checkpoint or vary stage between them (what the evaluation used is not in a "
            "checkpoint)");
  EXPECT_EQ(error_of(pipeline(climb + R"(,{"id":"evaluate"},{"id":"checkpoint"},{"id":"select"})")),
            "pipeline[0].params.genes: 'used' needs an evaluate stage before it with no "
            "checkpoint or vary stage between them (what the evaluation used is not in a "
            "checkpoint)");
  EXPECT_EQ(error_of(pipeline(R"({"id":"evaluate"},)" + climb +
                              R"(,{"id":"log"},{"id":"checkpoint"},{"id":"select"})")),
            "");
  // All genes (the default) may follow anything.
  EXPECT_EQ(
      error_of(pipeline(R"({"id":"evaluate"},{"id":"checkpoint"},)"
                        R"({"id":"hill-climb","params":{"move":"gaussian"}},{"id":"select"})")),
      "");
}

TEST(Experiment, IdentityHashIgnoresStopOnly) {
  auto a = resolve_config(base());
  auto b = a;
  b["stop"]["generations"] = 7;
  EXPECT_EQ(config_identity_hash(a), config_identity_hash(b));
  b["seed"] = 2;
  EXPECT_NE(config_identity_hash(a), config_identity_hash(b));
}

TEST(Experiment, AnnotatedConfigParsesBackToTheSameConfig) {
  const auto r = resolve_config(base());
  const std::string text = annotate_config(r);
  EXPECT_NE(text.find("// the run seed"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text, nullptr, true, true), r);
}

}  // namespace
}  // namespace gnp

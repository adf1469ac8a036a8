#include "compare/plan.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/json_io.hpp"

namespace gnp::compare {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Plan : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("gnp-compare-plan-" + std::to_string(::getpid()));
  void SetUp() override {
    fs::create_directories(dir);
    write_file_atomic(dir / "evolve.json", R"({
      "seed": 1, "population_size": 300,
      "genome": {"id": "gnp", "params": {"library": ["ball-angle",
        {"id": "controller", "name": "n", "params": {"controller": {"id": "trained",
          "params": {"train": {"steps": 120000}}}}}]}},
      "problem": {"id": "soccer", "params": {"episodes": 6}},
      "stop": {"generations": 100000, "max_evaluations": 16500},
      "after_run": [{"id": "soccer-test"}]})");
    write_file_atomic(dir / "train.json", R"({"steps": 120000, "seed": 4})");
  }
  void TearDown() override { fs::remove_all(dir); }

  compare_config config() const {
    const json j = {
        {"scoring", {{"problem", {{"id", "soccer"}}}}},
        {"seeds", 2},
        {"methods",
         {{{"name", "e"}, {"kind", "evolve"}, {"config", (dir / "evolve.json").string()}},
          {{"name", "t"}, {"kind", "train"}, {"config", (dir / "train.json").string()}},
          {{"name", "c"}, {"kind", "controller"}, {"controller", "pursue"}}}},
        {"overrides", {{"evolve", {{"checkpoint", {{"keep_last", 1}}}}}}},
        {"quick",
         {{"train", {{"steps", 3000}}},
          {"evolve", {{"stop", {{"generations", 2}, {"max_evaluations", 0}}}}},
          {"node_training", {{"steps", 500}}}}}};
    return compare_config::from_json(j, "c.json");
  }
};

TEST_F(Plan, TheSeedTheOverridesAndTheQuickPatchesMakeTheMethodConfig) {
  const compare_config c = config();
  json e = method_config(c, c.methods[0], 7);
  EXPECT_EQ(e.at("seed"), 7);
  EXPECT_FALSE(e.contains("after_run"));
  EXPECT_EQ(e.at("checkpoint").at("keep_last"), 1);
  EXPECT_EQ(e.at("stop").at("generations"), 100000);
  const compare_config q = c.with_quick();
  e = method_config(q, q.methods[0], 7);
  EXPECT_EQ(e.at("stop"), (json{{"generations", 2}, {"max_evaluations", 0}}));
  EXPECT_EQ(e.at("population_size"), 300);
  const json& train = e.at("genome")
                          .at("params")
                          .at("library")
                          .at(1)
                          .at("params")
                          .at("controller")
                          .at("params")
                          .at("train");
  EXPECT_EQ(train.at("steps"), 500);
  EXPECT_FALSE(train.contains("seed"));  // derived from the run seed when resolved
  const json t = method_config(q, q.methods[1], 7);
  EXPECT_EQ(t.at("steps"), 3000);
  EXPECT_EQ(t.at("seed"), 7);
  EXPECT_EQ(method_config(q, q.methods[2], 7).at("id"), "pursue");
}

TEST_F(Plan, OneMethodSeedPerMethodAndSeedKeyedByItsInputs) {
  const compare_config c = config();
  const auto plan = make_plan(c, dir / "out");
  ASSERT_EQ(plan.size(), 3u);
  ASSERT_EQ(plan[0].size(), 2u);
  EXPECT_EQ(plan[0][1].dir, dir / "out" / "methods" / "e" / "seed-2");
  EXPECT_TRUE(plan[0][0].first_seed);
  EXPECT_FALSE(plan[0][1].first_seed);
  EXPECT_NE(plan[0][0].key, plan[0][1].key);
  EXPECT_EQ(make_plan(c, dir / "out")[1][1].key, plan[1][1].key);
  // An edited method config changes its key and no other.
  write_file_atomic(dir / "train.json", R"({"steps": 100000, "seed": 4})");
  const auto edited = make_plan(c, dir / "out");
  EXPECT_NE(edited[1][0].key, plan[1][0].key);
  EXPECT_EQ(edited[0][0].key, plan[0][0].key);
  EXPECT_EQ(edited[2][0].key, plan[2][0].key);
  // The quick profile is another input.
  EXPECT_NE(make_plan(c.with_quick(), dir / "out")[0][0].key, plan[0][0].key);
  EXPECT_FALSE(finished(plan[0][0]));
}

}  // namespace
}  // namespace gnp::compare

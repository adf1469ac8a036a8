#include "compare/compare_config.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/json_io.hpp"

namespace gnp::compare {
namespace {

using nlohmann::json;

std::string source(const std::string& relative) {
  return std::string(GNP_SOURCE_DIR) + "/" + relative;
}

json base() {
  return json::parse(R"({
    "scoring": {"problem": {"id": "soccer", "params": {"episodes": 2, "episode": {"steps": 600}}}},
    "methods": [{"name": "flc", "kind": "controller", "controller": "flc-pursuit"}]})");
}

// The message of the input_error `from_json` throws for `config`.
std::string error_of(const json& config) {
  try {
    (void)compare_config::from_json(config, "c.json");
  } catch (const input_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(CompareConfig, DefaultsFillEverythingButMethodsAndScoring) {
  const compare_config c = compare_config::from_json(base(), "c.json");
  EXPECT_EQ(c.seeds.size(), 10u);
  EXPECT_EQ(c.seeds.back(), 10u);
  ASSERT_EQ(c.scenarios.size(), 5u);
  EXPECT_EQ(c.scenarios[0].at("id"), "test-set");
  EXPECT_EQ(c.scenarios[4].at("id"), "close-to-wall-4");
  EXPECT_EQ(c.traces.size(), 4u);
  EXPECT_FALSE(c.test_episodes);
  EXPECT_EQ(c.reference, "");
  EXPECT_TRUE(c.pairs.empty());
  EXPECT_EQ(c.overrides, (json{{"train", json::object()}, {"evolve", json::object()}}));
  EXPECT_EQ(c.scoring_source, "inline");
  EXPECT_EQ(c.scoring_problem.at("params").at("episodes"), 2);
  ASSERT_EQ(c.methods.size(), 1u);
  EXPECT_EQ(c.methods[0].kind, method_kind::controller);
  EXPECT_EQ(c.methods[0].label, "flc");
  EXPECT_EQ(c.methods[0].controller.at("id"), "flc-pursuit");
  EXPECT_EQ(c.methods[0].features.at("extra_stage"), "");
  EXPECT_FALSE(c.quick_applied);
}

/// Method paths are relative to the source tree, as for every shipped config.
struct in_source_tree {
  std::filesystem::path was = std::filesystem::current_path();
  in_source_tree() { std::filesystem::current_path(GNP_SOURCE_DIR); }
  ~in_source_tree() { std::filesystem::current_path(was); }
  in_source_tree(const in_source_tree&) = delete;
  in_source_tree& operator=(const in_source_tree&) = delete;
};

TEST(CompareConfig, TheShippedConfigParsesWithTheFlagshipsProblem) {
  const in_source_tree cd;
  json raw = read_json_file("configs/compare.json");
  // The flagship variant without hill-climbing may not exist yet in this tree.
  if (!std::filesystem::exists("configs/gnp-frl-no-hc.json")) {
    auto& ms = raw["methods"];
    for (auto it = ms.begin(); it != ms.end(); ++it)
      if (it->value("config", "") == "configs/gnp-frl-no-hc.json") {
        ms.erase(it);
        break;
      }
  }
  const compare_config c = compare_config::from_json(raw, "configs/compare.json");
  EXPECT_EQ(c.scoring_source, "configs/gnp-frl.json");
  EXPECT_EQ(c.seeds.size(), 10u);
  EXPECT_EQ(c.methods.size(), 17u);
  EXPECT_EQ(c.reference, "gnp-frl");
  EXPECT_GE(c.pairs.size(), 3u);
  const json flagship = read_json_file(source("configs/gnp-frl.json"));
  const json& raw_fitness = flagship.at("problem").at("params").at("fitness");
  EXPECT_EQ(c.scoring_problem.at("params").at("fitness").at("id"),
            raw_fitness.is_string() ? raw_fitness : raw_fitness.at("id"));
}

TEST(CompareConfig, EveryShippedSuiteSharesTheFullSuitesBatteryAndRows) {
  // Same inputs, same method-seed folders: the reports can share them. A row of the full suite
  // keeps its name's meaning in every other suite; the flagship suite has no row of its own. A
  // held-out suite (compare-held-out-*) tests the same rows on scenarios none of the battery's.
  const in_source_tree cd;
  const compare_config full =
      compare_config::from_json(read_json_file("configs/compare.json"), "configs/compare.json");
  std::vector<std::string> suites;
  for (const auto& e : std::filesystem::directory_iterator("configs")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("compare-", 0) == 0 && e.path().extension() == ".json")
      suites.push_back("configs/" + name);
  }
  std::sort(suites.begin(), suites.end());
  ASSERT_GE(suites.size(), 2U);
  for (const std::string& path : suites) {
    const compare_config part = compare_config::from_json(read_json_file(path), path);
    const bool held_out = path.rfind("configs/compare-held-out-", 0) == 0;
    EXPECT_EQ(part.seeds, full.seeds) << path;
    EXPECT_EQ(part.scoring_problem, full.scoring_problem) << path;
    if (held_out) {
      for (const auto& s : part.scenarios)
        EXPECT_EQ(std::find(full.scenarios.begin(), full.scenarios.end(), s), full.scenarios.end())
            << path << " " << s.dump();
    } else {
      EXPECT_EQ(part.scenarios, full.scenarios) << path;
      EXPECT_EQ(part.traces, full.traces) << path;
    }
    EXPECT_EQ(part.overrides, full.overrides) << path;
    EXPECT_EQ(part.reference, "gnp-frl") << path;
    ASSERT_GE(part.methods.size(), held_out ? 4U : 6U) << path;
    for (const compare_method& m : part.methods) {
      const auto it = std::find_if(full.methods.begin(), full.methods.end(),
                                   [&](const compare_method& f) { return f.name == m.name; });
      if (it == full.methods.end()) {
        EXPECT_NE(path, "configs/compare-flagship.json") << m.name;
        continue;
      }
      EXPECT_EQ(it->kind, m.kind) << path << " " << m.name;
      EXPECT_EQ(it->config, m.config) << path << " " << m.name;
      EXPECT_EQ(it->controller, m.controller) << path << " " << m.name;
    }
  }
}

TEST(CompareConfig, SeedsAreACountOrAListOfDistinctSeeds) {
  json j = base();
  j["seeds"] = 3;
  EXPECT_EQ(compare_config::from_json(j, "c.json").seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  j["seeds"] = {7, 2};
  EXPECT_EQ(compare_config::from_json(j, "c.json").seeds, (std::vector<std::uint64_t>{7, 2}));
  j["seeds"] = 0;
  EXPECT_NE(error_of(j).find("c.json: seeds: a seed count must be"), std::string::npos);
  j["seeds"] = {1, 1};
  EXPECT_NE(error_of(j).find("c.json: seeds[1]: seed 1 is listed twice"), std::string::npos);
  j["seeds"] = {1, -2};
  EXPECT_NE(error_of(j).find("seeds[1]: must be an integer >= 0"), std::string::npos);
  j["seeds"] = "five";
  EXPECT_NE(error_of(j).find("c.json: seeds:"), std::string::npos);

  compare_config c = compare_config::from_json(base(), "c.json");
  c.set_seed_count(2);
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{1, 2}));
  try {
    c.set_seed_count(0);
    FAIL() << "no error";
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "--seeds: must be in [1, 100000], got 0");
  }
}

TEST(CompareConfig, BadMethodsNameTheField) {
  json j = base();
  j["methods"][0]["kind"] = "bogus";
  EXPECT_EQ(error_of(j),
            "c.json: methods[0].kind: must be one of controller, train, evolve, got \"bogus\"");
  j = base();
  j["methods"][0].erase("kind");
  EXPECT_EQ(error_of(j), "c.json: methods[0].kind: is required");
  j = base();
  j["methods"].push_back({{"name", "t"}, {"kind", "train"}, {"config", "no/such/file.json"}});
  EXPECT_EQ(error_of(j), "c.json: methods[1].config: no such file 'no/such/file.json'");
  j = base();
  j["methods"].push_back(j["methods"][0]);
  EXPECT_EQ(error_of(j), "c.json: methods[1].name: 'flc' names two methods");
  j = base();
  j["methods"][0]["name"] = "a/b";
  EXPECT_NE(error_of(j).find("c.json: methods[0].name:"), std::string::npos);
  j = base();
  j["methods"][0]["colour"] = "red";
  EXPECT_NE(error_of(j).find("c.json: methods[0].colour: unknown key"), std::string::npos);
  j = base();
  j["methods"][0]["controller"] = "no-such-controller";
  EXPECT_NE(error_of(j).find("c.json: methods[0].controller.id:"), std::string::npos);
  j = base();
  j["methods"][0]["features"] = {{"speed", "fast"}};
  EXPECT_NE(error_of(j).find("c.json: methods[0].features.speed: unknown key"), std::string::npos);
  j = base();
  j["reference"] = "nobody";
  EXPECT_EQ(error_of(j), "c.json: reference: 'nobody' is not one of the methods");
  j = base();
  j["pairs"] = json::array({json::array({"flc", "nobody"})});
  EXPECT_EQ(error_of(j), "c.json: pairs[0][1]: \"nobody\" is not one of the methods");
  j["pairs"] = json::array({json::array({"flc"})});
  EXPECT_NE(error_of(j).find("c.json: pairs[0]: must be a pair of method names"),
            std::string::npos);
  j = base();
  j["methods"] = json::array();
  EXPECT_NE(error_of(j).find("c.json: methods: must be a non-empty array"), std::string::npos);
}

TEST(CompareConfig, MethodConfigFilesAreChecked) {
  json j = base();
  j["methods"].push_back(
      {{"name", "frl"}, {"kind", "train"}, {"config", source("configs/train/fuzzy-rl.json")}});
  j["methods"].push_back(
      {{"name", "gnp"}, {"kind", "evolve"}, {"config", source("configs/gnp-pursuit.json")}});
  const compare_config c = compare_config::from_json(j, "c.json");
  EXPECT_EQ(c.methods[1].kind, method_kind::train);
  EXPECT_EQ(c.methods[2].kind, method_kind::evolve);

  // A training config with a bad field is reported with its own file and field.
  const auto dir =
      std::filesystem::temp_directory_path() / ("gnp-compare-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "bad-train.json", R"({"alpha": 0})");
  j = base();
  j["methods"].push_back(
      {{"name", "t"}, {"kind", "train"}, {"config", (dir / "bad-train.json").string()}});
  EXPECT_NE(error_of(j).find("bad-train.json: alpha:"), std::string::npos);
  // An evolution config must be a GNP soccer experiment.
  write_file_atomic(dir / "sphere.json", read_text_file(source("configs/sphere.json")));
  j = base();
  j["methods"].push_back(
      {{"name", "s"}, {"kind", "evolve"}, {"config", (dir / "sphere.json").string()}});
  EXPECT_NE(error_of(j).find("sphere.json: genome.id: compare evolves gnp genomes only"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(CompareConfig, ScoringAndTestAreValidated) {
  json j = base();
  j.erase("scoring");
  EXPECT_EQ(error_of(j), "c.json: scoring: is required");
  j["scoring"] = {{"problem_of", "no/such/config.json"}};
  EXPECT_EQ(error_of(j), "c.json: scoring.problem_of: no such file 'no/such/config.json'");
  j["scoring"] = {{"problem", {{"id", "soccer"}, {"params", {{"episodes", 0}}}}}};
  EXPECT_NE(error_of(j).find("c.json: scoring.problem.params.episodes:"), std::string::npos);
  j = base();
  j["test"] = {{"scenarios", {"test-set", "no-such-scenario"}}};
  EXPECT_NE(error_of(j).find("c.json: test.scenarios[1].id:"), std::string::npos);
  j["test"] = {{"scenarios", {"test-set"}}, {"traces", {"close-to-wall-1"}}};
  EXPECT_EQ(error_of(j),
            "c.json: test.traces[0]: \"close-to-wall-1\" is not one of test.scenarios");
  j["test"] = {{"scenarios", {"test-set", "test-set"}}, {"traces", json::array()}};
  EXPECT_NE(error_of(j).find("c.json: test.scenarios[1]: 'test-set' is listed twice"),
            std::string::npos);
  j = base();
  j["quick"] = {{"evolve", 3}};
  EXPECT_EQ(error_of(j), "c.json: quick.evolve: must be an object, got integer 3");
  j["quick"] = {{"generations", 3}};
  EXPECT_NE(error_of(j).find("c.json: quick.generations:"), std::string::npos);
}

TEST(CompareQuick, ShrinksTheScoringAndTheTest) {
  json j = base();
  j["quick"] = {{"scoring", {{"params", {{"episode", {{"steps", 120}}}}}}}, {"test_episodes", 3}};
  const compare_config q = compare_config::from_json(j, "c.json").with_quick();
  EXPECT_TRUE(q.quick_applied);
  EXPECT_EQ(q.scoring_problem.at("params").at("episode").at("steps"), 120);
  EXPECT_EQ(q.scoring_problem.at("params").at("episodes"), 2);
  EXPECT_EQ(q.test_episodes, 3u);
}

}  // namespace
}  // namespace gnp::compare

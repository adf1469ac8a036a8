#include "soccer/trained_nodes.hpp"

#include <gtest/gtest.h>

#include "control/model_store.hpp"
#include "control/trainer.hpp"
#include "core/experiment.hpp"

namespace gnp::soccer {
namespace {

using nlohmann::json;

json training(const json& seed) {
  json t = {{"controller", {{"id", "fuzzy-rl"}, {"params", {{"speed_mps", 0.8}}}}},
            {"steps", 3000},
            {"episode", {{"steps", 300}}}};
  if (!seed.is_null()) t["seed"] = seed;
  return t;
}

json trained_node(const char* name, const json& seed) {
  return {
      {"id", "controller"},
      {"name", name},
      {"params", {{"controller", {{"id", "trained"}, {"params", {{"train", training(seed)}}}}}}}};
}

// A GNP experiment with two derived nodes (the same training config, other names) and one whose
// training config fixes its seed.
json experiment(std::uint64_t seed) {
  return {{"seed", seed},
          {"population_size", 4},
          {"genome",
           {{"id", "gnp"},
            {"params",
             {{"library",
               {"ball-angle", trained_node("pursuit_a", nullptr),
                trained_node("pursuit_b", nullptr), trained_node("fixed", 5)}},
              {"nodes_per_function", 1}}}}},
          {"problem", {{"id", "soccer"}, {"params", {{"episodes", 1}}}}},
          {"pipeline",
           {{{"id", "evaluate"}},
            {{"id", "checkpoint"}},
            {{"id", "select"}, {"params", {{"tournament_size", 2}}}},
            {{"id", "vary"},
             {"params",
              {{"elites", 1},
               {"crossover_offspring", 1},
               {"mutation_offspring", 2},
               {"crossover", "gnp-crossover"},
               {"mutation", "gnp-mutation"}}}}}}};
}

const json& train_of(const json& resolved, std::size_t entry) {
  return resolved.at("genome")
      .at("params")
      .at("library")
      .at(entry)
      .at("params")
      .at("controller")
      .at("params")
      .at("train");
}

struct TrainedNodes : ::testing::Test {};

TEST_F(TrainedNodes, SeedlessTrainingConfigsTakeASeedDerivedFromTheRunAndTheName) {
  const json one = resolve_config(experiment(1));
  const json two = resolve_config(experiment(2));
  const json again = resolve_config(experiment(1));
  // The resolved config (RUN/config.json) carries the derived seed.
  EXPECT_EQ(train_of(one, 1).at("seed"), node_training_seed(1, "pursuit_a"));
  EXPECT_EQ(train_of(one, 2).at("seed"), node_training_seed(1, "pursuit_b"));
  EXPECT_NE(train_of(one, 1).at("seed"), train_of(one, 2).at("seed"));
  EXPECT_NE(train_of(one, 1).at("seed"), train_of(two, 1).at("seed"));
  EXPECT_EQ(train_of(one, 1), train_of(again, 1));
  // A seed the config gives is kept; resolving a resolved config changes nothing.
  EXPECT_EQ(train_of(one, 3).at("seed"), 5);
  EXPECT_EQ(train_of(two, 3).at("seed"), 5);
  EXPECT_EQ(resolve_config(one), one);
  EXPECT_LT(node_training_seed(1, "pursuit_a"), std::uint64_t{1} << 32);
}

TEST_F(TrainedNodes, TwoSeedsTrainDifferentModelsTheSameSeedIdenticalOnes) {
  const auto model_of = [](std::uint64_t run_seed) {
    const json resolved = resolve_config(experiment(run_seed));
    const auto config = control::train_config::from_json(train_of(resolved, 1));
    control::model_store store;  // trained again, not taken from another store
    return std::make_pair(control::model_key(config), store.model(config));
  };
  const auto [key1, model1] = model_of(1);
  const auto [key2, model2] = model_of(2);
  const auto [key1_again, model1_again] = model_of(1);
  EXPECT_NE(key1, key2);
  EXPECT_NE(model1.at("state"), model2.at("state"));
  EXPECT_EQ(key1, key1_again);
  EXPECT_EQ(model1.dump(), model1_again.dump());
}

TEST_F(TrainedNodes, PatchesReachEveryInlineTrainingConfig) {
  json config = experiment(1);
  config = patch_node_training(std::move(config), {{"steps", 1000}});
  std::vector<std::string> names;
  for_each_node_training(config, [&](json& train, const std::string& name) {
    EXPECT_EQ(train.at("steps"), 1000);
    names.push_back(name);
  });
  EXPECT_EQ(names, (std::vector<std::string>{"pursuit_a", "pursuit_b", "fixed"}));
  // Not a GNP library: nothing to do.
  EXPECT_EQ(derive_node_training_seeds(json{{"genome", "real-vector"}}, 3),
            (json{{"genome", "real-vector"}}));
}

}  // namespace
}  // namespace gnp::soccer

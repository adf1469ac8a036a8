#include "control/model_cache.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "sim/controller.hpp"

namespace gnp::control {
namespace {

namespace fs = std::filesystem;

nlohmann::json small_training(std::uint64_t seed) {
  return {{"controller", {{"id", "fuzzy-rl"}, {"params", {{"speed_mps", 0.8}}}}},
          {"steps", 3000},
          {"episode", {{"steps", 300}}},
          {"seed", seed}};
}

struct ModelCache : ::testing::Test {
  fs::path dir =
      fs::temp_directory_path() /
      ("gnp-model-cache-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override {
    fs::remove_all(dir);
    forget_models();
    set_model_cache_directory(dir);
  }
  void TearDown() override {
    set_model_cache_directory({});
    forget_models();
    fs::remove_all(dir);
  }
};

TEST_F(ModelCache, TrainsOnceAndWritesTheModelNamedByItsHash) {
  const auto cfg = train_config::from_json(small_training(3));
  const auto a = cached_model(cfg);
  const std::string key = model_key(cfg);
  EXPECT_EQ(a.at("training").at("config_sha256"), key);
  const fs::path file = dir / ("fuzzy-rl-" + key.substr(0, 16) + ".json");
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(read_json_file(file), a);
  EXPECT_EQ(cached_model(cfg), a);
  // Another seed is another model.
  const auto b = cached_model(train_config::from_json(small_training(4)));
  EXPECT_NE(model_key(train_config::from_json(small_training(4))), key);
  EXPECT_NE(b.at("state"), a.at("state"));
}

TEST_F(ModelCache, ReadsTheCacheDirectoryInsteadOfTraining) {
  const auto cfg = train_config::from_json(small_training(5));
  const auto trained = cached_model(cfg);
  const fs::path file = dir / ("fuzzy-rl-" + model_key(cfg).substr(0, 16) + ".json");
  // A marker only the file has: the next lookup must come from the file, not from training.
  nlohmann::json marked = trained;
  marked["training"]["marker"] = "from disk";
  write_file_atomic(file, dump_pretty(marked));
  forget_models();
  EXPECT_EQ(cached_model(cfg).at("training").at("marker"), "from disk");
}

TEST_F(ModelCache, RetrainsWhenTheCachedFileIsForeignOrDamaged) {
  const auto cfg = train_config::from_json(small_training(6));
  const auto trained = cached_model(cfg);
  const fs::path file = dir / ("fuzzy-rl-" + model_key(cfg).substr(0, 16) + ".json");
  nlohmann::json foreign = trained;
  foreign["training"]["config_sha256"] = "0000";
  write_file_atomic(file, dump_pretty(foreign));
  forget_models();
  EXPECT_EQ(cached_model(cfg), trained);
  write_file_atomic(file, "{ not json");
  forget_models();
  EXPECT_EQ(cached_model(cfg), trained);
}

TEST_F(ModelCache, SaveModelsWritesWhatMemoryHolds) {
  set_model_cache_directory({});
  const auto cfg = train_config::from_json(small_training(7));
  const auto m = cached_model(cfg);
  EXPECT_FALSE(fs::exists(dir));
  const auto written = save_models(dir);
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(read_json_file(written.front()), m);
  EXPECT_TRUE(save_models(dir).empty());  // already there
}

TEST_F(ModelCache, TrainedControllerDrivesLikeTheModel) {
  const nlohmann::json spec = {{"id", "trained"}, {"params", {{"train", small_training(8)}}}};
  const auto resolved = sim::controller_registry().resolve(spec, "controller");
  // The resolved reference carries the whole training config, so a run's identity names it.
  EXPECT_EQ(resolved.at("params").at("train").at("alpha"), 0.1);
  EXPECT_EQ(resolved.at("params").at("mode"), "greedy");
  const auto a = sim::controller_registry().create(resolved, "controller");
  const auto b = sim::controller_registry().create(resolved, "controller");
  EXPECT_EQ(a->to_json(), b->to_json());
  const auto m = cached_model(train_config::from_json(small_training(8)));
  EXPECT_EQ(a->to_json(), m.at("state"));
}

TEST_F(ModelCache, BadTrainingConfigIsNamed) {
  const nlohmann::json spec = {{"id", "trained"}, {"params", {{"train", {{"alpha", 0}}}}}};
  try {
    sim::controller_registry().resolve(spec, "node");
    FAIL() << "accepted alpha 0";
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "node.params.train.alpha: must be in (0, 1], got 0.0");
  }
}

}  // namespace
}  // namespace gnp::control

#include "control/model_store.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/json_io.hpp"

namespace gnp::control {
namespace {

namespace fs = std::filesystem;

nlohmann::json small_training(std::uint64_t seed) {
  return {{"controller", {{"id", "fuzzy-rl"}, {"params", {{"speed_mps", 0.8}}}}},
          {"steps", 3000},
          {"episode", {{"steps", 300}}},
          {"seed", seed}};
}

struct ModelStore : ::testing::Test {
  fs::path dir =
      fs::temp_directory_path() /
      ("gnp-model-store-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { fs::remove_all(dir); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path file_of(const train_config& cfg) const {
    return dir / ("fuzzy-rl-" + model_key(cfg).substr(0, 16) + ".json");
  }
};

TEST_F(ModelStore, TrainsOnceAndWritesTheModelNamedByItsHash) {
  model_store store(dir);
  const auto cfg = train_config::from_json(small_training(3));
  const nlohmann::json a = store.model(cfg);
  EXPECT_EQ(a.at("training").at("config_sha256"), model_key(cfg));
  ASSERT_TRUE(fs::exists(file_of(cfg)));
  EXPECT_EQ(read_json_file(file_of(cfg)), a);
  EXPECT_EQ(&store.model(cfg), &store.model(cfg.resolved));
  EXPECT_EQ(store.trained_count(), 1u);
  // Another seed is another model.
  const auto other = train_config::from_json(small_training(4));
  EXPECT_NE(model_key(other), model_key(cfg));
  EXPECT_NE(store.model(other).at("state"), a.at("state"));
  EXPECT_EQ(store.trained_count(), 2u);
}

TEST_F(ModelStore, AStoreWithoutADirectoryWritesNothing) {
  model_store store;
  const auto cfg = train_config::from_json(small_training(3));
  EXPECT_TRUE(store.model(cfg).is_object());
  EXPECT_FALSE(fs::exists(dir));
}

TEST_F(ModelStore, ReadsItsDirectoryInsteadOfTraining) {
  const auto cfg = train_config::from_json(small_training(5));
  nlohmann::json marked = model_store(dir).model(cfg);
  // A marker only the file has: the next store must take the file, not train.
  marked["training"]["marker"] = "from disk";
  write_file_atomic(file_of(cfg), dump_pretty(marked));
  model_store again(dir);
  EXPECT_EQ(again.model(cfg).at("training").at("marker"), "from disk");
  EXPECT_EQ(again.trained_count(), 0u);
}

TEST_F(ModelStore, TrainsAgainWhenTheFileIsForeignOrDamaged) {
  const auto cfg = train_config::from_json(small_training(6));
  const nlohmann::json trained = model_store(dir).model(cfg);
  nlohmann::json foreign = trained;
  foreign["training"]["config_sha256"] = "0000";
  write_file_atomic(file_of(cfg), dump_pretty(foreign));
  EXPECT_EQ(model_store(dir).model(cfg), trained);
  write_file_atomic(file_of(cfg), "{ not json");
  model_store store(dir);
  EXPECT_EQ(store.model(cfg), trained);
  EXPECT_EQ(store.trained_count(), 1u);
  EXPECT_EQ(read_json_file(file_of(cfg)), trained);
}

TEST_F(ModelStore, TakesModelsFromUpstreamAndCopiesThemIntoItsDirectory) {
  model_store shared;
  const auto cfg = train_config::from_json(small_training(7));
  model_store run_a(dir / "a", nullptr, &shared);
  model_store run_b(dir / "b", nullptr, &shared);
  const nlohmann::json a = run_a.model(cfg);
  EXPECT_EQ(run_b.model(cfg), a);
  EXPECT_EQ(shared.trained_count(), 1u);
  EXPECT_EQ(run_a.trained_count() + run_b.trained_count(), 0u);
  EXPECT_EQ(read_json_file(dir / "a" / file_of(cfg).filename()), a);
  EXPECT_EQ(read_json_file(dir / "b" / file_of(cfg).filename()), a);
}

TEST_F(ModelStore, ThreadsAskingForOneModelTrainItOnce) {
  model_store store(dir);
  const auto cfg = train_config::from_json(small_training(8));
  std::vector<const nlohmann::json*> got(4, nullptr);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] { got[t] = &store.model(cfg); });
  for (auto& th : threads)
    th.join();
  for (const auto* g : got)
    EXPECT_EQ(g, got.front());
  EXPECT_EQ(store.trained_count(), 1u);
}

TEST_F(ModelStore, ABadTrainingConfigIsNamed) {
  model_store store;
  try {
    store.model(nlohmann::json{{"alpha", 0}});
    FAIL() << "accepted alpha 0";
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "train.alpha: must be in (0, 1], got 0.0");
  }
}

}  // namespace
}  // namespace gnp::control

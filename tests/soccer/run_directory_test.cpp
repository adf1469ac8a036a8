#include "soccer/run_directory.hpp"

#include <unistd.h>

#include <algorithm>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "core/checkpoint.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"

namespace gnp::soccer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json sphere(long long generations) {
  json c = json::parse(R"({"seed": 2, "population_size": 10,
    "genome": {"id": "real-vector", "params": {"dimension": 3}}, "problem": {"id": "sphere"},
    "checkpoint": {"keep_last": 10, "coalesce": false}})");
  c["stop"] = {{"generations", generations}};
  return resolve_config(c);
}

struct RunDirectory : ::testing::Test {
  fs::path dir =
      fs::temp_directory_path() / ("gnp-run-directory-" + std::to_string(::getpid()) + "-" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { fs::remove_all(dir); }
  void TearDown() override { fs::remove_all(dir); }

  int start(const json& resolved, run_start how, std::ostream* warnings = nullptr) {
    run_request request;
    request.settings.dir = dir;
    request.settings.quiet = true;
    request.threads = 1;
    run_or_resume_options o;
    o.start = how;
    o.rewrite_config = how == run_start::resume;
    o.warnings = warnings;
    return run_or_resume(resolved, request, o);
  }
};

TEST_F(RunDirectory, FreshRefusesARunResumeContinuesIt) {
  EXPECT_EQ(start(sphere(3), run_start::fresh), 0);
  EXPECT_EQ(list_checkpoints(dir / "checkpoints").size(), 3u);
  EXPECT_THROW(start(sphere(3), run_start::fresh), input_error);
  EXPECT_EQ(start(sphere(5), run_start::resume), 0);
  EXPECT_EQ(list_checkpoints(dir / "checkpoints").back().first, 4u);
  EXPECT_EQ(read_json_file(dir / "config.json").at("stop").at("generations"), 5);
  const fs::path other = dir.string() + "-none";
  run_request request;
  request.settings.dir = other;
  run_or_resume_options o;
  o.start = run_start::resume;
  EXPECT_THROW(run_or_resume(sphere(3), request, o), input_error);
}

TEST_F(RunDirectory, AnUnreadableCheckpointIsKeptAsCorruptNeverDeleted) {
  ASSERT_EQ(start(sphere(3), run_start::fresh), 0);
  const auto newest = list_checkpoints(dir / "checkpoints").back().second;
  write_file_atomic(newest, "{\"format\": \"gnp-checkpoint\", truncated");
  std::ostringstream warnings;
  EXPECT_EQ(start(sphere(4), run_start::resume_or_fresh, &warnings), 0);
  EXPECT_TRUE(fs::exists(newest.string() + ".corrupt"));
  EXPECT_NE(warnings.str().find("kept as " + newest.filename().string() + ".corrupt"),
            std::string::npos);
  EXPECT_EQ(list_checkpoints(dir / "checkpoints").back().first, 3u);
  // Reading a run renames nothing.
  const auto again = list_checkpoints(dir / "checkpoints").back().second;
  write_file_atomic(again, "not json");
  bool used = false;
  EXPECT_TRUE(use_newest_checkpoint(
      dir, config_identity_hash(sphere(4)), false, nullptr,
      [&](const json& doc, const fs::path&) { used = doc.at("generation") == 2; }));
  EXPECT_TRUE(used);
  EXPECT_TRUE(fs::exists(again));
  // Nothing readable at all: started again in place, the bad files kept.
  for (const auto& [generation, file] : list_checkpoints(dir / "checkpoints"))
    write_file_atomic(file, "not json");
  EXPECT_EQ(start(sphere(2), run_start::resume_or_fresh), 0);
  EXPECT_TRUE(fs::exists(newest.string() + ".corrupt"));
  EXPECT_EQ(list_checkpoints(dir / "checkpoints").size(), 2u);
}

// The plug-in ids of `doc` in the kebab case of this version: `ball_angle` is `ball-angle`.
// Only string values change, and only those a registry knows in the other form; keys and
// user-chosen node names (`frl_pursuit`) stay.
json with_kebab_ids(const json& doc) {
  static const std::set<std::string> renamed = {
      "ball_angle",         "ball_distance",
      "wall_distance",      "wall_angle",
      "forward_medium",     "turn_left_large",
      "turn_right_large",   "hill_climb",
      "gnp_crossover",      "gnp_mutation",
      "ball_pursuit_fuzzy", "wall_avoidance",
      "speed_control",      "single_connection_or_function"};
  if (doc.is_string() && renamed.count(doc.get<std::string>()) != 0) {
    std::string id = doc.get<std::string>();
    std::replace(id.begin(), id.end(), '_', '-');
    return id;
  }
  json out = doc;
  if (doc.is_object())
    for (auto& [key, value] : out.items())
      value = with_kebab_ids(value);
  if (doc.is_array())
    for (auto& value : out)
      value = with_kebab_ids(value);
  return out;
}

TEST_F(RunDirectory, ARunOfAnEarlierConfigFormKeepsItsCheckpoints) {
  // Generation 1 of a flagship-family run written when the GNP-RL parameters were flat keys
  // (epsilon, alpha, ..., q_init) of genome.params; its config.json is the config the checkpoint
  // embeds. (Its ids are put in this version's style here: an earlier id is refused, by design.)
  json doc = with_kebab_ids(read_json_file(fs::path(GNP_SOURCE_DIR) /
                                           "tests/soccer/data/flat-learner-keys-gen-000001.json"));
  const json& old_config = doc.at("config");
  ASSERT_TRUE(old_config.at("genome").at("params").contains("q_init"));
  doc["config_sha256"] = config_identity_hash(old_config);
  doc["content_sha256"] = checkpoint_checksum_placeholder();
  std::string bytes = doc.dump();
  seal_checkpoint(bytes, "json");
  fs::create_directories(dir / "checkpoints");
  write_file_atomic(dir / "config.json", old_config.dump(2));
  write_file_atomic(dir / "checkpoints" / "gen-000001.json", bytes);
  // Resolved now, the config reads as the learner object and hashes otherwise...
  const json now = resolve_config(old_config);
  EXPECT_TRUE(now.at("genome").at("params").contains("learner"));
  const std::string now_hash = config_identity_hash(now);
  ASSERT_NE(now_hash, doc.at("config_sha256").get<std::string>());
  EXPECT_THROW(read_checkpoint_document(dir / "checkpoints" / "gen-000001.json", now_hash),
               input_error);
  // ...but the checkpoint belongs to the config.json beside it, so the run still reads.
  bool used = false;
  EXPECT_TRUE(use_newest_checkpoint(
      dir, now_hash, false, nullptr,
      [&](const json& d, const fs::path&) { used = d.at("generation") == 1; }));
  EXPECT_TRUE(used);
  // A config.json edited since is another config: its checkpoints are refused.
  json edited = old_config;
  edited["population_size"] = 7;
  write_file_atomic(dir / "config.json", edited.dump(2));
  EXPECT_THROW(use_newest_checkpoint(dir, config_identity_hash(resolve_config(edited)), false,
                                     nullptr, [](const json&, const fs::path&) {}),
               input_error);
}

TEST(RunExperiment, RefusesWhatIsNotASoccerRun) {
  EXPECT_THROW(load_run_experiment("/nonexistent-run"), input_error);
  const json c = json::parse(R"({"genome": {"id": "real-vector"}, "problem": {"id": "sphere"}})");
  control::model_store models;
  EXPECT_THROW(load_soccer_experiment(c, "x.json", models), input_error);
  // The file and the field are told apart: `FILE: field`, not `FILE.field`.
  try {
    load_soccer_experiment(json::parse(R"({"seed": -3})"), "runs/a/config.json", models);
    FAIL() << "a config without a genome was accepted";
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("runs/a/config.json: genome: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace gnp::soccer

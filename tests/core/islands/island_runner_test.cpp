#include "core/islands/island_runner.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include <sstream>

#include <gtest/gtest.h>

#include "core/checkpoint.hpp"
#include "core/experiment.hpp"
#include "core/genomes/real_vector.hpp"
#include "core/islands/island_config.hpp"
#include "core/islands/island_link.hpp"
#include "core/islands/manifest.hpp"
#include "core/json_io.hpp"

namespace gnp {
namespace {

nlohmann::json config(int generations, nlohmann::json islands) {
  return {{"seed", 3},
          {"population_size", 16},
          {"genome", {{"id", "real-vector"}, {"params", {{"dimension", 4}}}}},
          {"problem", "rastrigin"},
          {"stop", {{"generations", generations}}},
          {"checkpoint", {{"keep_last", 100}}},
          {"islands", std::move(islands)}};
}

std::filesystem::path fresh_islands_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("gnp_islands_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

run_request request_for(const std::filesystem::path& dir, int threads) {
  run_request req;
  req.settings.dir = dir;
  req.settings.quiet = true;
  req.threads = threads;
  return req;
}

int run_islands_in(const std::filesystem::path& dir, const nlohmann::json& raw, int threads) {
  const auto resolved = resolve_config(raw);
  write_file_atomic(dir / "config.json", dump_pretty(resolved));
  return run_islands_in_process(resolved, request_for(dir, threads));
}

std::string islands_without_timing(const std::filesystem::path& file) {
  nlohmann::json j = read_document(file);
  j.erase("timing");
  return j.dump();
}

// Every byte of two island runs but the timing objects and timing.csv (with `final_only`, only
// the newest checkpoint of each island: a resumed run's older ones hold its shorter stop).
void expect_same_run(const std::filesystem::path& a, const std::filesystem::path& b,
                     std::size_t islands, bool final_only = false) {
  EXPECT_EQ(read_text_file(a / "stats.csv"), read_text_file(b / "stats.csv"));
  EXPECT_EQ(read_text_file(a / "best.json"), read_text_file(b / "best.json"));
  for (const auto& [g, m] : list_manifests(a))
    EXPECT_EQ(read_text_file(m), read_text_file(b / "checkpoints" / m.filename())) << m;
  for (std::size_t i = 0; i < islands; ++i) {
    const auto da = island_directory(a, i), db = island_directory(b, i);
    EXPECT_EQ(read_text_file(da / "stats.csv"), read_text_file(db / "stats.csv"));
    const auto ca = list_checkpoints(da / "checkpoints"), cb = list_checkpoints(db / "checkpoints");
    ASSERT_EQ(ca.size(), cb.size());
    for (std::size_t k = final_only ? ca.size() - 1 : 0; k < ca.size(); ++k)
      EXPECT_EQ(islands_without_timing(ca[k].second), islands_without_timing(cb[k].second))
          << ca[k].second;
  }
}

TEST(IslandsParallel, LayoutManifestsAndMigrationRecords) {
  const auto d = fresh_islands_dir("layout");
  ASSERT_EQ(
      run_islands_in(d, config(7, {{"count", 3}, {"migration_interval", 3}, {"migrants", 2}}), 1),
      0);
  // A manifest per generation, naming every island's checkpoint of it.
  const auto manifests = list_manifests(d);
  ASSERT_EQ(manifests.size(), 7U);
  const auto m = read_document(manifests.back().second);
  EXPECT_EQ(m.at("generation"), 6);
  EXPECT_EQ(m.at("islands"), 3);
  for (const auto& f : m.at("files"))
    EXPECT_TRUE(std::filesystem::exists(d / f.get<std::string>())) << f;
  // Migrations after generations 2 and 5: ring, 2 migrants from island i-1, kept by id.
  for (const std::uint64_t g : {2, 5}) {
    const auto mg = read_document(d / "checkpoints" / manifest_file_name(g));
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& rec = mg.at("migrations").at(i);
      ASSERT_FALSE(rec.is_null()) << "generation " << g << " island " << i;
      EXPECT_EQ(rec.at("from"), (nlohmann::json{(i + 2) % 3, (i + 2) % 3}));
      const auto doc =
          read_document(island_directory(d, i) / "checkpoints" / checkpoint_file_name(g, "json"));
      for (const auto& id : rec.at("ids")) {
        EXPECT_EQ(island_of_id(id.get<std::uint64_t>()), (i + 2) % 3);
        bool present = false;
        for (const auto& ind : doc.at("population"))
          present = present || ind.at("id") == id;
        EXPECT_TRUE(present) << "immigrant " << id << " not in island " << i << "'s checkpoint";
      }
    }
  }
  EXPECT_TRUE(
      read_document(d / "checkpoints" / manifest_file_name(3)).at("migrations").at(0).is_null());
  // Merged stats: one row per island per generation, generation-major.
  const std::string stats = read_text_file(d / "stats.csv");
  EXPECT_EQ(stats.substr(0, stats.find('\n')),
            "island,generation,evaluations,best,mean,median,worst,stddev,unique_genomes,"
            "best_so_far,top3_mean");
  EXPECT_EQ(std::count(stats.begin(), stats.end(), '\n'), 1 + 3 * 7);
  EXPECT_EQ(stats.substr(stats.find('\n') + 1, 4), "0,0,");
  // Each island has its own seed and ids.
  const auto c0 = read_document(island_directory(d, 0) / "checkpoints" / "gen-000000.json");
  const auto c1 = read_document(island_directory(d, 1) / "checkpoints" / "gen-000000.json");
  EXPECT_EQ(c0.at("seed"), island_seed(3, 0));
  EXPECT_EQ(c1.at("seed"), island_seed(3, 1));
  EXPECT_NE(c0.at("population").at(0).at("genome"), c1.at("population").at(0).at("genome"));
  EXPECT_EQ(c1.at("population").at(0).at("id"), island_first_id(1));
}

TEST(IslandsParallel, ThreadCountDoesNotChangeAnyByte) {
  const auto a = fresh_islands_dir("t1"), b = fresh_islands_dir("t2");
  const auto raw = config(8, {{"count", 2}, {"migration_interval", 2}, {"topology", "random"}});
  ASSERT_EQ(run_islands_in(a, raw, 1), 0);
  ASSERT_EQ(run_islands_in(b, raw, 2), 0);
  expect_same_run(a, b, 2);
}

TEST(IslandsParallel, ResumeEqualsUninterruptedRun) {
  const nlohmann::json islands = {{"count", 3},
                                  {"migration_interval", 2},
                                  {"topology", "fully_connected"},
                                  {"replacement", "random"}};
  const auto full = fresh_islands_dir("full"), part = fresh_islands_dir("part");
  ASSERT_EQ(run_islands_in(full, config(9, islands), 2), 0);
  ASSERT_EQ(run_islands_in(part, config(4, islands), 1), 0);
  // Continue to 9 generations, as `gnp resume --generations 9` does.
  const auto resolved = resolve_config(config(9, islands));
  write_file_atomic(part / "config.json", dump_pretty(resolved));
  ASSERT_EQ(resume_islands_in_process(resolved, request_for(part, 2), 0), 0);
  expect_same_run(full, part, 3, true);
  // Another island count is refused.
  EXPECT_THROW(resume_islands_in_process(resolved, request_for(part, 1), 2), input_error);
}

TEST(IslandsParallel, AManifestChangedAfterItWasWrittenIsPassedOverForAnOlderOne) {
  const nlohmann::json islands = {{"count", 2}, {"migration_interval", 2}};
  const auto full = fresh_islands_dir("seal_full"), part = fresh_islands_dir("seal_part");
  ASSERT_EQ(run_islands_in(full, config(6, islands), 1), 0);
  ASSERT_EQ(run_islands_in(part, config(4, islands), 1), 0);
  // The newest manifest with one value changed by hand: its checksum no longer matches.
  const auto newest = list_manifests(part).back().second;
  nlohmann::json m = read_document(newest);
  EXPECT_TRUE(m.contains("content_sha256"));
  m["migrations"] = nlohmann::json::array({nullptr, nullptr});
  write_file_atomic(newest, dump_pretty(m));
  std::ostringstream log;
  const auto resolved = resolve_config(config(6, islands));
  const auto point = find_resume_point(part, 2, config_identity_hash(resolved), &log);
  EXPECT_LT(point.generation, 3u);
  EXPECT_NE(log.str().find("does not match its checksum"), std::string::npos) << log.str();
  // Resumed from the older one, the run ends as the uninterrupted one.
  write_file_atomic(part / "config.json", dump_pretty(resolved));
  ASSERT_EQ(resume_islands_in_process(resolved, request_for(part, 1), 0), 0);
  expect_same_run(full, part, 2, true);
}

TEST(IslandsParallel, BudgetCountsEveryIsland) {
  auto raw = config(1000, {{"count", 2}});
  raw["stop"]["max_evaluations"] = 200;
  const auto d = fresh_islands_dir("budget");
  ASSERT_EQ(run_islands_in(d, raw, 1), 0);
  const auto last = read_document(list_manifests(d).back().second);
  // 16 + 14 per generation and island (2 elites): 200 are reached after generation 6.
  EXPECT_EQ(last.at("generation"), 6);
  std::uint64_t total = 0;
  for (const auto& f : last.at("files"))
    total += read_document(d / f.get<std::string>()).at("evaluations").get<std::uint64_t>();
  EXPECT_GE(total, 200U);
  EXPECT_LT(total, 260U);
}

// Fails in generation 2 on island 1 only (it recognises the island by its seed).
class island_failing_problem final : public problem<real_vector> {
 public:
  evaluation evaluate(real_vector& g, const eval_context& ctx) const override {
    if (ctx.seed == island_seed(3, 1) && ctx.generation == 2) throw std::runtime_error("boom");
    return {-g.values[0], {}, {}};
  }
};

[[maybe_unused]] const bool island_runner_test_registered = [] {
  problem_registry<real_vector>().add({"test-island-failing", "fails on island 1", schema(),
                                       [](const nlohmann::json&, const real_vector_space&)
                                           -> std::unique_ptr<problem<real_vector>> {
                                         return std::make_unique<island_failing_problem>();
                                       }});
  return true;
}();

TEST(IslandsParallel, AFailingIslandEndsAllWithItsError) {
  auto raw = config(6, {{"count", 3}, {"timeout_seconds", 60}});
  raw["problem"] = "test-island-failing";
  const auto d = fresh_islands_dir("failing");
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run_islands_in(d, raw, 1);
    FAIL() << "expected a failure";
  } catch (const island_failure&) {
    FAIL() << "the echo of the failure was reported instead of the failure";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("boom"), std::string::npos) << e.what();
  }
  // The other islands did not wait for their timeout.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(30));
  // The newest manifest is of a generation every island completed.
  const auto manifests = list_manifests(d);
  ASSERT_FALSE(manifests.empty());
  EXPECT_LE(manifests.back().first, 1U);
}

}  // namespace
}  // namespace gnp

#include "core/engine.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>

#include <gtest/gtest.h>

#include "core/checkpoint.hpp"
#include "core/experiment.hpp"
#include "core/genomes/real_vector.hpp"
#include "core/json_io.hpp"
#include "core/signals.hpp"
#include "tests/allocation_counter.hpp"

// Every allocation of the process is counted, so that a test can see what a generation costs.
GNP_DEFINE_ALLOCATION_COUNTER()

namespace gnp {
namespace {

// A problem that fails on one genome, to check that failures name the individual.
class failing_problem final : public problem<real_vector> {
 public:
  evaluation evaluate(real_vector& g, const eval_context& ctx) const override {
    if (ctx.slot == 7) throw std::runtime_error("boom");
    return {-g.values[0], {}, {}};
  }
};

[[maybe_unused]] const bool engine_test_registered = [] {
  problem_registry<real_vector>().add({"test-failing", "fails on slot 7", schema(),
                                       [](const nlohmann::json&, const real_vector_space&)
                                           -> std::unique_ptr<problem<real_vector>> {
                                         return std::make_unique<failing_problem>();
                                       }});
  return true;
}();

nlohmann::json config(const std::string& problem, int generations) {
  return {{"seed", 5},
          {"population_size", 40},
          {"genome", {{"id", "real-vector"}, {"params", {{"dimension", 6}}}}},
          {"problem", problem},
          {"stop", {{"generations", generations}}},
          // Every generation written, so that runs compare file for file (coalescing is tested
          // on its own below).
          {"checkpoint", {{"keep_last", 100}, {"coalesce", false}}}};
}

std::filesystem::path fresh_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("gnp_engine_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d / "checkpoints");
  return d;
}

int run_in(const std::filesystem::path& dir, const nlohmann::json& raw, int threads) {
  const auto resolved = resolve_config(raw);
  write_file_atomic(dir / "config.json", dump_pretty(resolved));
  run_request req;
  req.settings.dir = dir;
  req.settings.quiet = true;
  req.threads = threads;
  return make_experiment(resolved)->run(req);
}

/// Resumes the run in `dir` from its newest checkpoint with the config `raw`, on one thread.
int resume_in(const std::filesystem::path& dir, const nlohmann::json& raw) {
  const auto resolved = resolve_config(raw);
  const auto doc = read_checkpoint_document(list_checkpoints(dir / "checkpoints").back().second,
                                            config_identity_hash(resolved));
  write_file_atomic(dir / "config.json", dump_pretty(resolved));
  run_request req;
  req.settings.dir = dir;
  req.settings.quiet = true;
  req.threads = 1;
  return make_experiment(resolved)->resume(doc, req);
}

std::string without_timing(const std::filesystem::path& file) {
  nlohmann::json j = read_document(file);
  j.erase("timing");
  return j.dump();
}

TEST(EngineParallel, ThreadCountDoesNotChangeAnyByte) {
  const auto a = fresh_dir("t1"), b = fresh_dir("t2");
  ASSERT_EQ(run_in(a, config("rastrigin", 8), 1), 0);
  ASSERT_EQ(run_in(b, config("rastrigin", 8), 2), 0);
  EXPECT_EQ(read_text_file(a / "stats.csv"), read_text_file(b / "stats.csv"));
  const auto ca = list_checkpoints(a / "checkpoints"), cb = list_checkpoints(b / "checkpoints");
  ASSERT_EQ(ca.size(), 8U);
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t i = 0; i < ca.size(); ++i)
    EXPECT_EQ(without_timing(ca[i].second), without_timing(cb[i].second)) << ca[i].second;
}

nlohmann::json climbing(int generations) {
  auto c = config("rastrigin", generations);
  c["pipeline"] = nlohmann::json::parse(R"([
    {"id": "evaluate"},
    {"id": "hill-climb", "params": {"top_k": 2, "attempts": 4, "move": "gaussian", "genes": "used"}},
    {"id": "log"}, {"id": "checkpoint"}, {"id": "select"},
    {"id": "vary", "params": {"crossover": "sbx", "mutation": "gaussian"}}])");
  return c;
}

TEST(EngineParallel, HillClimbingTalliesItsMovesAndAResumeCarriesThemOn) {
  const auto full = fresh_dir("climb_full"), part = fresh_dir("climb_part");
  ASSERT_EQ(run_in(full, climbing(9), 2), 0);
  ASSERT_EQ(run_in(part, climbing(4), 1), 0);
  ASSERT_EQ(resume_in(part, climbing(9)), 0);
  EXPECT_EQ(read_text_file(full / "stats.csv"), read_text_file(part / "stats.csv"));
  const auto last = list_checkpoints(full / "checkpoints").back().second;
  EXPECT_EQ(without_timing(last),
            without_timing(list_checkpoints(part / "checkpoints").back().second));
  const auto counters = read_document(last).at("counters");
  // 9 generations (0..8), 2 individuals, 4 attempts each.
  EXPECT_EQ(counters.at("hill_climb.attempts"), 9 * 2 * 4);
  const auto changed = counters.at("hill_climb.changed").get<std::uint64_t>();
  const auto accepted = counters.at("hill_climb.accepted").get<std::uint64_t>();
  // The Gaussian mutation moves each gene with a rate: some candidates are their parent.
  EXPECT_GT(changed, 0u);
  EXPECT_LT(changed, 9u * 2 * 4);
  EXPECT_GT(accepted, 0u);
  EXPECT_LE(accepted, changed);
  // Runs without the stage write no tallies: their checkpoints are as before.
  const auto plain = fresh_dir("climb_plain");
  ASSERT_EQ(run_in(plain, config("rastrigin", 2), 1), 0);
  EXPECT_FALSE(
      read_document(list_checkpoints(plain / "checkpoints").back().second).contains("counters"));
}

TEST(EngineParallel, ResumeEqualsUninterruptedRun) {
  const auto full = fresh_dir("full"), part = fresh_dir("part");
  ASSERT_EQ(run_in(full, config("rastrigin", 12), 2), 0);
  ASSERT_EQ(run_in(part, config("rastrigin", 5), 2), 0);
  // Continue the short run to 12 generations, as `gnp resume --generations 12` does.
  ASSERT_EQ(resume_in(part, config("rastrigin", 12)), 0);
  EXPECT_EQ(read_text_file(full / "stats.csv"), read_text_file(part / "stats.csv"));
  EXPECT_EQ(without_timing(full / "checkpoints" / "gen-000011.json"),
            without_timing(part / "checkpoints" / "gen-000011.json"));
}

std::vector<std::uint64_t> checkpoint_generations(const std::filesystem::path& run) {
  std::vector<std::uint64_t> out;
  for (const auto& [gen, path] : list_checkpoints(run / "checkpoints"))
    out.push_back(gen);
  return out;
}

TEST(EngineParallel, CheckpointEveryNWritesItsMultiplesAndTheLastGenerationWithTheSameBytes) {
  const auto each = fresh_dir("each"), sparse = fresh_dir("sparse");
  ASSERT_EQ(run_in(each, config("rastrigin", 25), 2), 0);
  auto raw = config("rastrigin", 25);
  raw["checkpoint"]["every"] = 10;
  ASSERT_EQ(run_in(sparse, raw, 2), 0);
  EXPECT_EQ(checkpoint_generations(sparse), (std::vector<std::uint64_t>{0, 10, 20, 24}));
  // Saving less often changes nothing the run computes, nor its identity.
  EXPECT_EQ(config_identity_hash(resolve_config(raw)),
            config_identity_hash(resolve_config(config("rastrigin", 25))));
  EXPECT_EQ(read_text_file(each / "stats.csv"), read_text_file(sparse / "stats.csv"));
  for (const char* name : {"gen-000010.json", "gen-000024.json"}) {
    nlohmann::json a = read_document(each / "checkpoints" / name);
    nlohmann::json b = read_document(sparse / "checkpoints" / name);
    for (auto* doc : {&a, &b}) {
      doc->erase("timing");
      doc->at("config").at("checkpoint").erase("every");
      doc->erase(checkpoint_checksum_key);  // over the config, `every` included
    }
    EXPECT_EQ(a, b) << name;
  }
}

TEST(EngineParallel, CheckpointEveryNResumesFromTheNewestMultipleExactly) {
  auto raw = config("rastrigin", 25);
  raw["checkpoint"]["every"] = 10;
  const auto full = fresh_dir("every_full"), cut = fresh_dir("every_cut");
  ASSERT_EQ(run_in(full, raw, 2), 0);
  ASSERT_EQ(run_in(cut, raw, 2), 0);
  // A kill -9 after generation 23 leaves generation 20 as the newest checkpoint.
  std::filesystem::remove(cut / "checkpoints" / "gen-000024.json");
  ASSERT_EQ(list_checkpoints(cut / "checkpoints").back().first, 20U);
  ASSERT_EQ(resume_in(cut, raw), 0);
  EXPECT_EQ(read_text_file(full / "stats.csv"), read_text_file(cut / "stats.csv"));
  EXPECT_EQ(without_timing(full / "checkpoints" / "gen-000024.json"),
            without_timing(cut / "checkpoints" / "gen-000024.json"));
}

TEST(EngineParallel, CheckpointSizeDoesNotGrowWithTheRunAndTheLastOneResumesExactly) {
  // 10,000 generations; 2,000 under the sanitizers, whose slowdown would make it a long test.
  const char* profile = std::getenv("GNP_TEST_PROFILE");
  const int generations = profile != nullptr && std::string(profile) == "sanitize" ? 2000 : 10000;
  auto raw = config("rastrigin", generations);
  raw["checkpoint"]["every"] = generations / 10;
  const auto full = fresh_dir("long_full"), cut = fresh_dir("long_cut");
  ASSERT_EQ(run_in(full, raw, 2), 0);
  const auto all = list_checkpoints(full / "checkpoints");
  ASSERT_EQ(all.size(), 11U);
  // Only the digits of the numbers differ from one checkpoint to the next (generation 0 is left
  // out: its individuals have no parents yet, and ids of one or two digits).
  std::uintmax_t smallest = std::filesystem::file_size(all[1].second), largest = smallest;
  for (std::size_t i = 1; i < all.size(); ++i) {
    smallest = std::min(smallest, std::filesystem::file_size(all[i].second));
    largest = std::max(largest, std::filesystem::file_size(all[i].second));
  }
  EXPECT_LT(static_cast<double>(largest), 1.03 * static_cast<double>(smallest))
      << smallest << " to " << largest << " bytes";
  // Resume from the checkpoint before the last one, as after a kill -9 in the last stretch: the
  // rows of stats.csv after it are cut and computed again.
  ASSERT_EQ(run_in(cut, raw, 1), 0);
  std::filesystem::remove(list_checkpoints(cut / "checkpoints").back().second);
  ASSERT_EQ(resume_in(cut, raw), 0);
  EXPECT_EQ(read_text_file(full / "stats.csv"), read_text_file(cut / "stats.csv"));
  EXPECT_EQ(without_timing(all.back().second),
            without_timing(cut / "checkpoints" / all.back().second.filename()));
}

TEST(EngineParallel, CoalescedCheckpointsHoldWhatTheWaitingOnesHoldAndKeepTheirMilestones) {
  // 600 cheap generations: most end while the previous checkpoint is still being written.
  auto waiting = config("rastrigin", 600);
  waiting["checkpoint"] = {{"keep_last", 100000}, {"keep_every", 100}, {"coalesce", false}};
  auto coalesced = waiting;
  coalesced["checkpoint"]["coalesce"] = true;
  EXPECT_EQ(config_identity_hash(resolve_config(waiting)),
            config_identity_hash(resolve_config(coalesced)));
  const auto all = fresh_dir("wait_all"), some = fresh_dir("coalesced");
  ASSERT_EQ(run_in(all, waiting, 1), 0);
  ASSERT_EQ(run_in(some, coalesced, 1), 0);
  EXPECT_EQ(read_text_file(all / "stats.csv"), read_text_file(some / "stats.csv"));
  const auto written = checkpoint_generations(some);
  EXPECT_EQ(checkpoint_generations(all).size(), 600u);
  // The milestones and the last generation are always there.
  for (const std::uint64_t g : {0, 100, 200, 300, 400, 500, 599})
    EXPECT_NE(std::find(written.begin(), written.end(), g), written.end()) << g;
  // Each written one is the waiting run's of that generation, but for the policy itself.
  const auto normalized = [](const std::filesystem::path& file) {
    nlohmann::json j = read_document(file);
    j.erase("timing");
    j.erase(checkpoint_checksum_key);
    j.at("config").at("checkpoint").erase("coalesce");
    return j;
  };
  for (const std::uint64_t g : written)
    EXPECT_EQ(normalized(some / "checkpoints" / checkpoint_file_name(g, "json")),
              normalized(all / "checkpoints" / checkpoint_file_name(g, "json")))
        << g;
  std::cout << "coalescing wrote " << written.size() << " of 600 generations\n";
  // A resume from one of them in the middle ends as the uninterrupted run.
  const std::uint64_t middle = written[written.size() / 2];
  for (const std::uint64_t g : written)
    if (g > middle) std::filesystem::remove(some / "checkpoints" / checkpoint_file_name(g, "json"));
  ASSERT_EQ(resume_in(some, coalesced), 0);
  EXPECT_EQ(read_text_file(all / "stats.csv"), read_text_file(some / "stats.csv"));
  EXPECT_EQ(normalized(some / "checkpoints" / "gen-000599.json"),
            normalized(all / "checkpoints" / "gen-000599.json"));
}

TEST(EngineParallel, AMinimumIntervalLeavesOutTheGenerationsBetweenWrites) {
  // 2,000 generations in far less than the interval: only the first and the last are written,
  // and the kept ones.
  auto raw = config("rastrigin", 2000);
  raw["checkpoint"] = {{"keep_last", 100000}, {"keep_every", 500}, {"min_interval", 600}};
  const auto d = fresh_dir("min_interval");
  ASSERT_EQ(run_in(d, raw, 1), 0);
  EXPECT_EQ(checkpoint_generations(d), (std::vector<std::uint64_t>{0, 500, 1000, 1500, 1999}));
  // Not part of the identity: the same run as with writes as often as possible.
  auto often = raw;
  often["checkpoint"]["min_interval"] = 0;
  EXPECT_EQ(config_identity_hash(resolve_config(raw)), config_identity_hash(resolve_config(often)));
  const auto e = fresh_dir("min_interval_0");
  ASSERT_EQ(run_in(e, often, 1), 0);
  EXPECT_EQ(read_text_file(d / "stats.csv"), read_text_file(e / "stats.csv"));
}

TEST(EngineParallel, QueuedMilestonesAllReachTheDiskWholeAndTheRunResumesFromOne) {
  // 3,000 generations of a fraction of a millisecond each with every 10th kept: far more kept
  // checkpoints than one fsync each could write while the loop runs; they queue and are written
  // in batches.
  auto raw = config("rastrigin", 3000);
  raw["checkpoint"] = {{"keep_last", 3}, {"keep_every", 10}};
  const auto d = fresh_dir("queued_milestones");
  ASSERT_EQ(run_in(d, raw, 1), 0);
  const auto written = checkpoint_generations(d);
  std::vector<std::uint64_t> milestones;
  for (const std::uint64_t g : written)
    if (g % 10 == 0) milestones.push_back(g);
  ASSERT_EQ(milestones.size(), 300u);
  EXPECT_EQ(written.back(), 2999u);
  const auto hash = config_identity_hash(resolve_config(raw));
  for (const std::uint64_t g : written)
    EXPECT_NO_THROW(
        read_checkpoint_document(d / "checkpoints" / checkpoint_file_name(g, "json"), hash))
        << g;
  const std::string stats = read_text_file(d / "stats.csv");
  // Resume from a milestone in the middle: the same history to the end.
  for (const std::uint64_t g : written)
    if (g > 1500) std::filesystem::remove(d / "checkpoints" / checkpoint_file_name(g, "json"));
  ASSERT_EQ(resume_in(d, raw), 0);
  EXPECT_EQ(read_text_file(d / "stats.csv"), stats);
  EXPECT_EQ(checkpoint_generations(d).size(), written.size());
}

TEST(Engine, AGenerationAllocatesNothingPerIndividual) {
  if (!gnp::test_support::allocation_counting)
    GTEST_SKIP()
        << "allocations are not counted under the sanitizers (tests/allocation_counter.hpp)";
  // Allocations per generation once the buffers have their sizes, for a population of 50 and
  // of 1,000, in a run with a folder (stats.csv, checkpoints every 10th generation written and
  // waited for, so that the writer's share is the same in every window counted).
  auto per_generation = [](int population) {
    auto raw = config("rastrigin", 1);
    raw["population_size"] = population;
    raw["checkpoint"] = {{"keep_last", 2}, {"every", 10}, {"coalesce", false}};
    auto count = [&](int generations) {
      raw["stop"]["generations"] = generations;
      const auto d = fresh_dir("allocations_" + std::to_string(population));
      const std::uint64_t before = gnp::test_support::allocations().load();
      EXPECT_EQ(run_in(d, raw, 1), 0);
      return gnp::test_support::allocations().load() - before;
    };
    const std::uint64_t short_run = count(20), long_run = count(220);
    return static_cast<double>(long_run - short_run) / 200.0;
  };
  const double small = per_generation(50), large = per_generation(1000);
  std::cout << "allocations per generation: population 50: " << small
            << ", population 1000: " << large << "\n";
  // None per individual: what remains is the writer's per checkpoint (its timing document,
  // file names, the directory listing of the retention policy, best.json), a few dozen spread
  // over the ten generations of each write.
  EXPECT_LT(large, 60.0);
  EXPECT_LT(large, small + 5.0);
}

TEST(Engine, CheckpointEveryIsRefusedForIslandRuns) {
  auto raw = config("rastrigin", 5);
  raw["checkpoint"]["every"] = 2;
  raw["islands"] = {{"count", 2}};
  try {
    resolve_config(raw);
    FAIL() << "expected an input_error";
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "checkpoint.every");
  }
  raw["checkpoint"]["every"] = 0;
  raw.erase("islands");
  EXPECT_THROW(resolve_config(raw), input_error);
}

TEST(EngineParallel, FitnessFailureNamesTheIndividualAndWritesNothing) {
  const auto d = fresh_dir("fail");
  try {
    run_in(d, config("test-failing", 3), 2);
    FAIL() << "expected a failure";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "problem 'test-failing' failed on individual 7 (id 7) in generation 0: boom");
  }
  EXPECT_TRUE(list_checkpoints(d / "checkpoints").empty());
}

TEST(Engine, SphereReachesOneMillionthWithinTheBudget) {
  const auto raw = read_json_file(std::filesystem::path(GNP_SOURCE_DIR) / "configs/sphere.json");
  const auto d = fresh_dir("sphere");
  ASSERT_EQ(run_in(d, raw, 2), 0);
  const auto last = read_document(list_checkpoints(d / "checkpoints").back().second);
  const double best_value = last.at("best").at("objectives").at(0).get<double>();
  EXPECT_LT(best_value, 1e-6);
  EXPECT_LE(last.at("evaluations").get<int>(), 50000);
}

TEST(Engine, StatsRowPerGenerationAndBestSoFarNeverDecreases) {
  const auto d = fresh_dir("stats");
  ASSERT_EQ(run_in(d, config("rastrigin", 6), 1), 0);
  std::ifstream in(d / "stats.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "generation,evaluations,best,mean,median,worst,stddev,unique_genomes,best_so_far,"
            "top3_mean");
  double previous = -1e300;
  int rows = 0;
  while (std::getline(in, line)) {
    const std::string head = line.substr(0, line.rfind(','));
    const double best_so_far = std::stod(head.substr(head.rfind(',') + 1));
    const double top3 = std::stod(line.substr(line.rfind(',') + 1));
    // best is the third column: generation,evaluations,best,...
    const std::size_t c1 = line.find(','), c2 = line.find(',', c1 + 1);
    const double best = std::stod(line.substr(c2 + 1, line.find(',', c2 + 1) - c2 - 1));
    EXPECT_LE(top3, best);
    EXPECT_GE(best_so_far, previous);
    previous = best_so_far;
    ++rows;
  }
  EXPECT_EQ(rows, 6);
}

TEST(Engine, EvaluationBudgetStopsTheRun) {
  auto raw = config("sphere", 1000);
  raw["stop"]["max_evaluations"] = 200;
  const auto d = fresh_dir("budget");
  ASSERT_EQ(run_in(d, raw, 1), 0);
  const auto last = read_document(list_checkpoints(d / "checkpoints").back().second);
  // 40 initial evaluations, then 38 new ones a generation (2 elites keep their fitness).
  EXPECT_GE(last.at("evaluations").get<int>(), 200);
  EXPECT_LT(last.at("evaluations").get<int>(), 240);
}

TEST(Engine, RetentionKeepsLastAndEveryNth) {
  auto raw = config("sphere", 25);
  raw["checkpoint"] = {{"keep_last", 2}, {"keep_every", 10}, {"coalesce", false}};
  const auto d = fresh_dir("retention");
  ASSERT_EQ(run_in(d, raw, 1), 0);
  std::vector<std::uint64_t> gens;
  for (const auto& [g, p] : list_checkpoints(d / "checkpoints"))
    gens.push_back(g);
  EXPECT_EQ(gens, (std::vector<std::uint64_t>{0, 10, 20, 23, 24}));
}

TEST(Engine, CborCheckpointsReadBack) {
  auto raw = config("sphere", 3);
  raw["checkpoint"]["format"] = "cbor";
  const auto d = fresh_dir("cbor");
  ASSERT_EQ(run_in(d, raw, 1), 0);
  const auto files = list_checkpoints(d / "checkpoints");
  ASSERT_EQ(files.back().second.extension(), ".cbor");
  const auto doc =
      read_checkpoint_document(files.back().second, config_identity_hash(resolve_config(raw)));
  EXPECT_EQ(doc.at("generation"), 2);
}

}  // namespace
}  // namespace gnp

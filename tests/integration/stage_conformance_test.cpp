// The stage contract (core/stage.hpp), on every registered stage of the real_vector kind (the
// standard stages are one template for every genome type, core/stages/standard_stages.hpp): in
// a run on `sphere`, with the stage at its place in the default pipeline (or after `evaluate`
// when it is not in it), 1 and 2 threads give the same bytes, and a run resumed from a middle
// checkpoint ends as the uninterrupted one does, so whatever state the stage keeps goes through
// the checkpoint and back; and a parameter it does not have is refused by name. `migrate` runs in
// island runs only (the experiment inserts it there), whose own tests (tests/core/islands) cover
// it; every other registered stage runs here.

#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "core/checkpoint.hpp"
#include "core/experiment.hpp"
#include "core/genomes/real_vector.hpp"
#include "core/json_io.hpp"
#include "core/stage.hpp"
#include "tests/integration/conformance_support.hpp"

namespace gnp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::set<std::string>& not_run_here() {
  static const std::set<std::string> s = {"migrate"};
  return s;
}

std::vector<std::string> stages_run_here() {
  std::vector<std::string> ids;
  for (const auto& id : stage_registry<real_vector>().ids())
    if (not_run_here().count(id) == 0) ids.push_back(id);
  return ids;
}

// Parameters a stage cannot do without (none has a default); a new stage with a required
// parameter fails the suite until it is given one here.
json example_params(const std::string& stage) {
  if (stage == "hill-climb") return {{"move", "gaussian"}, {"top_k", 2}, {"attempts", 3}};
  return json::object();
}

json config_with(const std::string& stage) {
  json c = {{"seed", 3},
            {"population_size", 16},
            {"genome", {{"id", "real-vector"}, {"params", {{"dimension", 4}}}}},
            {"problem", "sphere"},
            {"stop", {{"generations", 5}}},
            {"checkpoint", {{"keep_last", 100}, {"coalesce", false}}}};
  json pipeline = resolve_config(c).at("pipeline");
  bool present = false;
  for (const auto& s : pipeline)
    present = present || s.at("id") == stage;
  if (!present) {
    json with = json::array();
    for (const auto& s : pipeline) {
      with.push_back(s);
      if (s.at("id") == "evaluate")
        with.push_back({{"id", stage}, {"params", example_params(stage)}});
    }
    pipeline = with;
  }
  c["pipeline"] = pipeline;
  return c;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("gnp-stage-conformance-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d / "checkpoints");
  return d;
}

int run_in(const fs::path& dir, const json& resolved, int threads) {
  write_file_atomic(dir / "config.json", dump_pretty(resolved));
  run_request req;
  req.settings.dir = dir;
  req.settings.quiet = true;
  req.threads = threads;
  return make_experiment(resolved)->run(req);
}

std::string without_timing(const fs::path& file) {
  json j = read_document(file);
  j.erase("timing");
  return j.dump();
}

struct StageConformance : ::testing::TestWithParam<std::string> {};

TEST_P(StageConformance, SameBytesAtAnyThreadCountAndAcrossAResume) {
  const json resolved = resolve_config(config_with(GetParam()));
  const std::string name = conformance::id_test_name(GetParam());
  const fs::path one = fresh_dir(name + "-1"), two = fresh_dir(name + "-2");
  ASSERT_EQ(run_in(one, resolved, 1), 0);
  ASSERT_EQ(run_in(two, resolved, 2), 0);
  EXPECT_EQ(read_text_file(one / "stats.csv"), read_text_file(two / "stats.csv")) << GetParam();
  const auto last = list_checkpoints(one / "checkpoints").back().second;
  EXPECT_EQ(without_timing(last), without_timing(two / "checkpoints" / last.filename()))
      << GetParam();
  // Resumed from generation 2, on one thread, to the same end.
  const fs::path again = fresh_dir(name + "-resumed");
  fs::copy(one, again, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  for (const auto& [generation, file] : list_checkpoints(again / "checkpoints"))
    if (generation > 2) fs::remove(file);
  const auto middle = list_checkpoints(again / "checkpoints").back().second;
  run_request req;
  req.settings.dir = again;
  req.settings.quiet = true;
  req.threads = 1;
  ASSERT_EQ(make_experiment(resolved)->resume(
                read_checkpoint_document(middle, config_identity_hash(resolved)), req),
            0);
  EXPECT_EQ(read_text_file(again / "stats.csv"), read_text_file(one / "stats.csv")) << GetParam();
  EXPECT_EQ(without_timing(again / "checkpoints" / last.filename()), without_timing(last))
      << GetParam();
  for (const auto& d : {one, two, again})
    fs::remove_all(d);
}

TEST_P(StageConformance, AParameterItDoesNotHaveIsRefusedByName) {
  json params = example_params(GetParam());
  params["no_such_parameter"] = 1;
  try {
    (void)stage_registry<real_vector>().resolve(json{{"id", GetParam()}, {"params", params}},
                                                "pipeline[1]");
    ADD_FAILURE() << GetParam() << " accepted a parameter it does not have";
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "pipeline[1].params.no_such_parameter") << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, StageConformance, ::testing::ValuesIn(stages_run_here()),
                         conformance::param_name);

TEST(StageConformanceCoverage, EveryRegisteredStageRunsButTheNamedExceptions) {
  const auto ids = stage_registry<real_vector>().ids();
  for (const auto& id : not_run_here())
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end())
        << id << " is exempted from the suite but not registered";
  EXPECT_EQ(stages_run_here().size() + not_run_here().size(), ids.size());
  EXPECT_GE(stages_run_here().size(), 6U);  // evaluate, log, checkpoint, select, vary, hill_climb
}

}  // namespace
}  // namespace gnp

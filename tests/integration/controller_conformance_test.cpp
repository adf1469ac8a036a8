// The controller contract (sim/controller.hpp), checked on every registered controller id, in the
// manner of OpenSpiel's basic_tests: it builds, binds its models, clones into a copy that drives
// identically, restarts the same sequence on reset, is deterministic from its spec and seed, gives
// finite commands on random observations, round-trips its learned state and refuses a parameter
// it does not have, naming it. The suite runs over `controller_registry().ids()`, so a controller
// gets it by being registered; one whose required parameters have no default needs a sample spec
// in `sample_spec` below, or `EverySuiteRunBuildsItsController` fails naming it.

#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "control/model_store.hpp"
#include "control/trainer.hpp"
#include "core/experiment.hpp"
#include "core/json_io.hpp"
#include "sim/controller.hpp"
#include "soccer/run_directory.hpp"
#include "tests/integration/conformance_support.hpp"

namespace gnp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json tiny_training() {
  return {{"controller", {{"id", "fuzzy-rl"}, {"params", {{"speed_mps", 0.8}}}}},
          {"steps", 1500},
          {"episode", {{"steps", 300}}},
          {"seed", 11}};
}

/// What the ids that need more than their defaults are built from. A model file and a run
/// directory are made, in a temporary folder, only by the tests of the id that needs them (ctest
/// runs every test in a process of its own).
struct samples {
  fs::path dir =
      fs::temp_directory_path() / ("gnp-controller-conformance-" + std::to_string(::getpid()));
  ~samples() { fs::remove_all(dir); }

  json spec(const std::string& id) {
    if (id == "trained") return {{"id", "trained"}, {"params", {{"train", tiny_training()}}}};
    if (id == "model") {
      if (!fs::exists(dir / "model.json")) {
        fs::create_directories(dir);
        const auto trained = control::train(control::train_config::from_json(tiny_training()), 11);
        write_file_atomic(dir / "model.json", dump_pretty(trained.model));
      }
      return {{"id", "model"}, {"params", {{"file", (dir / "model.json").string()}}}};
    }
    if (id == "gnp-run") {
      if (!fs::exists(dir / "run")) make_run(dir / "run");
      return {{"id", "gnp-run"}, {"params", {{"run", (dir / "run").string()}}}};
    }
    return {{"id", id}, {"params", json::object()}};
  }

  static void make_run(const fs::path& run_dir) {
    const json run_config = json::parse(R"({
      "seed": 3, "population_size": 4,
      "genome": {"id": "gnp", "params": {"nodes_per_function": 1, "sub_nodes": 2}},
      "problem": {"id": "soccer", "params": {"episodes": 1, "episode": {"steps": 60}}},
      "pipeline": [{"id": "evaluate"}, {"id": "log"}, {"id": "checkpoint"},
        {"id": "select", "params": {"tournament_size": 2}},
        {"id": "vary", "params": {"elites": 1, "crossover_offspring": 1, "mutation_offspring": 2,
          "crossover": "gnp-crossover", "mutation": "gnp-mutation"}}],
      "stop": {"generations": 1}})");
    run_request request;
    request.settings.dir = run_dir;
    request.settings.quiet = true;
    request.threads = 1;
    soccer::run_or_resume(resolve_config(run_config), request, {});
  }
};

samples& sample_specs() {
  static samples s;
  return s;
}

/// A controller of `spec`, bound to `models`.
sim::controller_ptr make(const json& spec, model_source& models) {
  sim::controller_ptr c = sim::controller_registry().create(spec, "controller");
  c->bind_models(models);
  return c;
}

sim::episode_context context(std::uint64_t seed) {
  sim::episode_context ctx;
  ctx.seed = seed;
  ctx.episode_index = 2;
  ctx.max_steps = 200;
  return ctx;
}

struct ControllerConformance : ::testing::TestWithParam<std::string> {
  json spec() const { return sample_specs().spec(GetParam()); }
  control::model_store models;
};

TEST_P(ControllerConformance, EverySuiteRunBuildsItsController) {
  EXPECT_NO_THROW(make(spec(), models)) << GetParam() << " needs a sample spec in this suite";
}

TEST_P(ControllerConformance, CloneDrivesIdenticallyAndResetRestartsTheSequence) {
  // Odd lengths, so that state with a period of its own (a held command, a node's time budget)
  // is caught in the middle.
  constexpr std::uint64_t steps = 37, clone_at = 13;
  const auto a = make(spec(), models);
  a->reset(context(5));
  rng r = rng::stream(7, {tag("conformance")});
  std::vector<sim::observation> obs;
  for (std::uint64_t i = 0; i < steps; ++i)
    obs.push_back(conformance::random_observation(r, i));
  std::vector<sim::command> first;
  sim::controller_ptr b;
  for (const auto& o : obs) {
    if (o.step == clone_at) b = a->clone();
    first.push_back(a->act(o));
    if (b) {
      EXPECT_EQ(first.back(), b->act(o)) << GetParam() << " clone, step " << o.step;
    }
  }
  a->reset(context(5));
  for (std::size_t i = 0; i < obs.size(); ++i)
    EXPECT_EQ(a->act(obs[i]), first[i]) << GetParam() << " after reset, step " << i;
}

TEST_P(ControllerConformance, TheSameSpecAndSeedGiveTheSameCommands) {
  const auto a = make(spec(), models);
  const auto b = make(spec(), models);
  a->reset(context(9));
  b->reset(context(9));
  rng r = rng::stream(8, {tag("conformance")});
  for (std::uint64_t i = 0; i < 37; ++i) {
    const sim::observation o = conformance::random_observation(r, i);
    EXPECT_EQ(a->act(o), b->act(o)) << GetParam() << " step " << i;
  }
}

TEST_P(ControllerConformance, CommandsAreFiniteOnRandomObservations) {
  const auto c = make(spec(), models);
  rng r = rng::stream(9, {tag("conformance")});
  for (std::uint64_t episode = 0; episode < 3; ++episode) {
    c->reset(context(episode));
    const bool learns = c->learns();
    sim::observation o = conformance::random_observation(r, 0);
    for (std::uint64_t i = 0; i < 100; ++i) {
      const sim::command cmd = c->act(o);
      for (const double v : {cmd.left_mps, cmd.right_mps, cmd.speed_mps, cmd.steer_deg})
        ASSERT_TRUE(std::isfinite(v)) << GetParam() << " episode " << episode << " step " << i;
      o = conformance::random_observation(r, i + 1);
      if (learns) c->learn(o, r.uniform(-1.0, 1.0));
    }
    c->end_episode(o);
  }
}

TEST_P(ControllerConformance, LearnedStateRoundTrips) {
  const auto a = make(spec(), models);
  const auto b = make(spec(), models);
  const json state = a->to_json();
  ASSERT_NO_THROW(b->from_json(state)) << GetParam();
  EXPECT_EQ(b->to_json(), state) << GetParam();
}

TEST_P(ControllerConformance, AParameterItDoesNotHaveIsRefusedByName) {
  conformance::refuses_an_unknown_parameter(sim::controller_registry(), spec(), "controller");
}

INSTANTIATE_TEST_SUITE_P(Registered, ControllerConformance,
                         ::testing::ValuesIn(sim::controller_registry().ids()),
                         conformance::param_name);

}  // namespace
}  // namespace gnp

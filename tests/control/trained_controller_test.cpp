#include "control/trained_controller.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "control/model.hpp"
#include "control/model_store.hpp"
#include "core/error.hpp"

namespace gnp::control {
namespace {

nlohmann::json quick_training(std::uint64_t seed) {
  return {{"controller", {{"id", "fuzzy-rl"}, {"params", {{"speed_mps", 0.8}}}}},
          {"steps", 3000},
          {"episode", {{"steps", 300}}},
          {"seed", seed}};
}

TEST(TrainedController, BuildingOneTrainsNothingBindingItDrivesLikeTheModel) {
  const nlohmann::json spec = {{"id", "trained"}, {"params", {{"train", quick_training(8)}}}};
  const auto resolved = sim::controller_registry().resolve(spec, "controller");
  // The resolved reference carries the whole training config, so a run's identity names it.
  EXPECT_EQ(resolved.at("params").at("train").at("alpha"), 0.1);
  EXPECT_EQ(resolved.at("params").at("mode"), "greedy");
  auto a = sim::controller_registry().create(resolved, "controller");
  EXPECT_THROW(a->act({}), std::logic_error);
  model_store store;
  a->bind_models(store);
  EXPECT_EQ(store.trained_count(), 1u);
  auto b = sim::controller_registry().create(resolved, "controller");
  b->bind_models(store);
  EXPECT_EQ(store.trained_count(), 1u);
  EXPECT_EQ(a->to_json(), b->to_json());
  EXPECT_EQ(a->to_json(), store.model(train_config::from_json(quick_training(8))).at("state"));
  // A clone is bound too.
  const auto c = a->clone();
  EXPECT_EQ(c->to_json(), a->to_json());
  c->reset({});
  sim::observation obs;
  obs.ball_angle_deg = 30.0;
  obs.ball_distance_m = 0.4;
  a->reset({});
  const sim::command ca = a->act(obs), cc = c->act(obs);
  EXPECT_EQ(ca.left_mps, cc.left_mps);
  EXPECT_EQ(ca.right_mps, cc.right_mps);
}

TEST(TrainedController, ABadTrainingConfigIsNamedWhenResolved) {
  const nlohmann::json spec = {{"id", "trained"}, {"params", {{"train", {{"alpha", 0}}}}}};
  try {
    sim::controller_registry().resolve(spec, "node");
    FAIL() << "accepted alpha 0";
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "node.params.train.alpha: must be in (0, 1], got 0.0");
  }
}

TEST(TrainedController, AModelFileCannotHoldOne) {
  const nlohmann::json model = {
      {"format", "gnp.model"},
      {"version", 1},
      {"controller", {{"id", "trained"}, {"params", {{"train", quick_training(8)}}}}},
      {"state", nullptr}};
  try {
    model_controller(model, "m.json");
    FAIL() << "accepted";
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("m.json: controller: a model holds"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gnp::control

#include "control/trainer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "control/model.hpp"
#include "core/document_seal.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "test_util.hpp"

namespace gnp::control {
namespace {

train_config shipped(const std::string& name) {
  return train_config::from_json(read_json_file(test::source("configs/train/" + name + ".json")));
}

std::string error_of(const nlohmann::json& j) {
  try {
    train_config::from_json(j);
  } catch (const input_error& e) {
    return e.what();
  }
  return "";
}

TEST(TrainConfig, ShippedConfigsResolve) {
  for (const char* n : {"fuzzy-rl", "rl-fuzzified", "fuzzy-rl-avoid", "fuzzy-rl-multi",
                        "fuzzy-rl-near-wall", "fuzzy-rl-pursuit-speed"}) {
    const auto c = shipped(n);
    EXPECT_EQ(c.controller.at("params").at("mode"), "learning") << n;
    EXPECT_EQ(c.resolved.at("controller"), c.controller);
  }
}

TEST(TrainConfig, BadFieldsAreNamed) {
  EXPECT_EQ(error_of({{"alpha", 0}}), "alpha: must be in (0, 1], got 0.0");
  EXPECT_NE(error_of({{"stepz", 1}}).find("stepz"), std::string::npos);
  EXPECT_NE(error_of({{"steps", 0}}).find("steps"), std::string::npos);
  EXPECT_EQ(error_of({{"controller", "flc-pursuit"}}),
            "controller.id: 'flc-pursuit' is not a learning controller");
  EXPECT_NE(error_of({{"epsilon", {{"kind", "cosine"}}}}).find("epsilon.kind"), std::string::npos);
  EXPECT_NE(error_of({{"reward", "nope"}}).find("reward.id"), std::string::npos);
  EXPECT_NE(error_of({{"controller", {{"id", "fuzzy-rl"}, {"params", {{"partition", "x.fll"}}}}}})
                .find("controller.params.partition"),
            std::string::npos);
}

TEST(Trainer, FuzzyRlLearnsPursuitWellEnough) {
  const auto r = train(shipped("fuzzy-rl"), 1);
  EXPECT_EQ(r.steps, 120000u);
  EXPECT_EQ(r.curve.mean_abs_ball_angle_deg.size(), 120000u / 50u);
  const auto trained = test::run(*r.controller, "test-set");
  const auto flc = test::run(*test::make("flc-pursuit"), "test-set");
  EXPECT_LT(trained.mean_abs_angle_deg, 25.0);
  EXPECT_GE(10 * trained.balls, 8 * flc.balls);
  const auto& c = r.model.at("training").at("curve");
  EXPECT_LT(c.at("last_quarter").at("mean_abs_ball_angle_deg").get<double>(),
            c.at("first_quarter").at("mean_abs_ball_angle_deg").get<double>());
}

TEST(Trainer, MultiBehaviourAvoidsWallsAndStillPursues) {
  const auto multi = train(shipped("fuzzy-rl-multi"), 1);
  const auto pursuit = train(shipped("fuzzy-rl"), 1);
  const auto m = test::run(*multi.controller, "near-wall");
  const auto p = test::run(*pursuit.controller, "near-wall");
  EXPECT_LE(10 * m.close, 6 * p.close);
  EXPECT_GE(10 * m.balls, 7 * p.balls);
  const auto& c = multi.model.at("training").at("curve");
  EXPECT_LT(c.at("last_quarter").at("close_to_wall_steps").get<double>(),
            c.at("first_quarter").at("close_to_wall_steps").get<double>());
}

// The behaviour benchmarks of the flagship's trained nodes (docs/controllers.md, "Trained
// nodes"): each trained with its shipped config and seed 1, 20 episodes of 1200 steps.

const train_result& near_wall_node() {
  static const train_result r = train(shipped("fuzzy-rl-near-wall"), 1);
  return r;
}

TEST(TrainedNode, PursuitWithLearnedSpeedReachesMoreBallsThanAtFixedSpeed) {
  const auto node = train(shipped("fuzzy-rl-pursuit-speed"), 1);
  const auto fixed = train(shipped("fuzzy-rl"), 1);
  const auto n = test::run(*node.controller, "test-set");
  const auto f = test::run(*fixed.controller, "test-set");
  EXPECT_GE(100 * n.balls, 105 * f.balls) << n.balls << " vs " << f.balls;
  EXPECT_LT(n.mean_abs_angle_deg, 25.0);
}

TEST(TrainedNode, AvoidanceKeepsClearOfWallsFromCloseToWallStarts) {
  const auto node = train(shipped("fuzzy-rl-avoid"), 1);
  const auto t = test::run(*node.controller, "close-to-wall-1");
  EXPECT_EQ(t.close, 0U);
  EXPECT_EQ(t.contacts, 0U);
  EXPECT_GT(t.mean_speed_mps, 0.5);
}

TEST(TrainedNode, NearWallApproachReachesBallsAtWallsWithoutContactAndSlowsThere) {
  const auto& node = near_wall_node();
  const auto wall = test::run(*node.controller, "close-to-wall-1");
  const auto open = test::run(*node.controller, "test-set");
  const auto flc = test::run(*test::make("flc-pursuit-avoid"), "close-to-wall-1");
  const auto pursuit = test::run(*train(shipped("fuzzy-rl"), 1).controller, "close-to-wall-1");
  EXPECT_LE(wall.contacts, 2U);  // at most 0.1 per episode
  EXPECT_GE(10 * wall.balls, 12 * flc.balls) << wall.balls << " vs " << flc.balls;
  EXPECT_LE(2 * wall.close, pursuit.close) << wall.close << " vs " << pursuit.close;
  EXPECT_LT(wall.mean_speed_mps + 0.05, open.mean_speed_mps);  // speed is learned, not fixed
  // In the open it keeps pace with the hand-calibrated controller.
  EXPECT_GE(open.balls, test::run(*test::make("flc-pursuit-avoid"), "test-set").balls);
}

TEST(TrainedNode, JointSteeringSpeedActionsLearnFarWorseThanPerOutputConsequents) {
  // Two 2.4M-step trainings: minutes under the sanitizers, which add nothing to this claim; the
  // release build asserts it.
  if (const char* profile = std::getenv("GNP_TEST_PROFILE");
      profile && std::string(profile) == "sanitize")
    GTEST_SKIP() << "behavioural comparison, run in the release build";
  // The same partition, reward, steps and seed with one candidate per steering x speed pair.
  train_config joint = shipped("fuzzy-rl-near-wall");
  nlohmann::json raw = joint.resolved;
  raw["controller"]["params"]["consequents"] = "joint";
  joint = train_config::from_json(raw);
  const auto j = test::run(*train(joint, 1).controller, "close-to-wall-1");
  const auto p = test::run(*near_wall_node().controller, "close-to-wall-1");
  EXPECT_LE(10 * j.balls, 6 * p.balls) << j.balls << " vs " << p.balls;
}

TEST(Trainer, EpisodesEndingOnAReachStillSpendAllTheSteps) {
  nlohmann::json j = read_json_file(test::source("configs/train/fuzzy-rl.json"));
  j["steps"] = 5000;
  j["episode"] = {{"steps", 1200}, {"on_reach", "end"}};
  const auto r = train(train_config::from_json(j), 1);
  EXPECT_EQ(r.steps, 5000u);
  EXPECT_GT(r.episodes, 5u);  // 5 would be the count without early ends
  EXPECT_EQ(r.curve.mean_abs_ball_angle_deg.size(), 100u);
}

TEST(TrainerParallel, RunsAreIdenticalAtAnyThreadCount) {
  nlohmann::json j = read_json_file(test::source("configs/train/fuzzy-rl.json"));
  j["steps"] = 6000;
  const auto config = train_config::from_json(j);
  const auto one = train_runs(config, 3, 1);
  const auto two = train_runs(config, 3, 2);
  ASSERT_EQ(one.size(), 3u);
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_EQ(one[r].seed, 1 + r);
    EXPECT_EQ(dump_pretty(one[r].model), dump_pretty(two[r].model));
  }
  EXPECT_NE(one[0].model.at("state"), one[1].model.at("state"));
  EXPECT_EQ(one[0].model, train(config, 1).model);
  const std::string csv = curve_csv(one);
  EXPECT_EQ(csv, curve_csv(two));
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "step,mean_abs_ball_angle_deg_mean,mean_abs_ball_angle_deg_sd,"
            "mean_abs_ball_angle_deg_min,mean_abs_ball_angle_deg_max,close_to_wall_steps_mean,"
            "close_to_wall_steps_sd,close_to_wall_steps_min,close_to_wall_steps_max,"
            "balls_reached_mean,balls_reached_sd,balls_reached_min,balls_reached_max");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6000 / 50);
}

TEST(TrainConfig, SelectionIsOptionalAndCheckedByField) {
  nlohmann::json j = read_json_file(test::source("configs/train/fuzzy-rl.json"));
  // Without the key the resolved form has none, so earlier configs keep their identity.
  EXPECT_FALSE(train_config::from_json(j).resolved.contains("selection"));
  j["selection"] = {{"candidates", 3}};
  const auto c = train_config::from_json(j);
  EXPECT_EQ(c.candidates, 3u);
  EXPECT_EQ(c.validation_episodes, 12u);
  EXPECT_EQ(c.resolved.at("selection"),
            (nlohmann::json{
                {"candidates", 3}, {"episodes", 12}, {"reward", nullptr}, {"scenario", nullptr}}));
  EXPECT_EQ(c.validation_scenarios, std::vector<nlohmann::json>{c.scenario});
  EXPECT_EQ(c.validation_reward, c.reward);
  j["selection"]["reward"] = "wall-avoidance";
  EXPECT_EQ(train_config::from_json(j).validation_reward.at("id"), "wall-avoidance");
  EXPECT_NE(error_of({{"selection", {{"reward", "wall_avoidance"}}}}).find("selection.reward.id"),
            std::string::npos);
  EXPECT_NE(error_of({{"selection", {{"scenario", "near_wall"}}}}).find("selection.scenario.id"),
            std::string::npos);
  EXPECT_NE(error_of({{"selection", {{"scenario", {"near-wall", "nope"}}}}})
                .find("selection.scenario[1].id"),
            std::string::npos);
  EXPECT_NE(error_of({{"selection", {{"scenario", nlohmann::json::array()}}}})
                .find("selection.scenario: needs at least one"),
            std::string::npos);
  EXPECT_NE(error_of({{"selection", {{"candidates", 0}}}}).find("selection.candidates"),
            std::string::npos);
  EXPECT_NE(error_of({{"selection", {{"episodez", 2}}}}).find("selection.episodez"),
            std::string::npos);
}

TEST(Trainer, SelectionKeepsTheCandidateWithTheBestValidationReturn) {
  nlohmann::json j = read_json_file(test::source("configs/train/fuzzy-rl.json"));
  j["steps"] = 6000;
  j["selection"] = {{"candidates", 3}, {"episodes", 2}};
  const auto config = train_config::from_json(j);
  const auto r = train(config, 5);
  const auto& sel = r.model.at("training").at("selection");
  ASSERT_EQ(sel.at("candidates").size(), 3u);
  EXPECT_EQ(sel.at("candidates")[0].at("seed"), 5);
  std::size_t best = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    if (sel["candidates"][k]["validation_return"].get<double>() >
        sel["candidates"][best]["validation_return"].get<double>())
      best = k;
  }
  EXPECT_EQ(sel.at("chosen"), best);
  EXPECT_EQ(r.seed, 5u);
  EXPECT_EQ(r.chosen_seed, sel["candidates"][best]["seed"].get<std::uint64_t>());
  // The selection's record is part of the model, so `gnp train --out` writes a file that loads.
  EXPECT_NO_THROW(check_document_seal(r.model, "model"));
  // The candidates really differ, and the kept one is exactly that seed's single run.
  EXPECT_NE(sel["candidates"][0]["validation_return"], sel["candidates"][1]["validation_return"]);
  j.erase("selection");
  const auto alone = train(train_config::from_json(j), r.chosen_seed);
  EXPECT_EQ(r.model.at("state"), alone.model.at("state"));
  // Deterministic, like any training.
  EXPECT_EQ(dump_pretty(r.model), dump_pretty(train(config, 5).model));
  // Another validation reward, or scenario, scores the same candidates otherwise.
  j["selection"] = {{"candidates", 3}, {"episodes", 2}, {"reward", "wall-avoidance"}};
  const auto other = train(train_config::from_json(j), 5);
  const auto& sel2 = other.model.at("training").at("selection");
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(sel2["candidates"][k]["seed"], sel["candidates"][k]["seed"]);
    EXPECT_NE(sel2["candidates"][k]["validation_return"],
              sel["candidates"][k]["validation_return"]);
  }
  j["selection"] = {
      {"candidates", 3}, {"episodes", 1}, {"scenario", {"close-to-wall-1", "close-to-wall-3"}}};
  const auto third = train(train_config::from_json(j), 5);
  const auto& sel3 = third.model.at("training").at("selection").at("candidates");
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NE(sel3[k]["validation_return"], sel["candidates"][k]["validation_return"]);
}

TEST(Model, LoadsTheTrainedControllerFromAFile) {
  nlohmann::json j = read_json_file(test::source("configs/train/rl-fuzzified.json"));
  j["steps"] = 3000;
  const auto r = train(train_config::from_json(j), 4);
  const std::string path = ::testing::TempDir() + "/gnp-control-model.json";
  write_file_atomic(path, dump_pretty(r.model));
  const auto loaded = load_model(path);
  EXPECT_EQ(loaded->to_json(), r.controller->to_json());
  EXPECT_FALSE(loaded->learns());
  EXPECT_TRUE(load_model(path, "learning")->learns());
  const auto via_id = test::make(nlohmann::json{{"id", "model"}, {"params", {{"file", path}}}});
  const auto o = test::ball_at(33.0, 0.4);
  loaded->reset({});
  via_id->reset({});
  EXPECT_EQ(loaded->act(o), via_id->act(o));

  nlohmann::json bad = r.model;
  bad["format"] = "other";
  EXPECT_THROW(model_controller(bad, "m.json"), input_error);
  bad = r.model;
  bad["state"]["q"]["values"][0].erase(0);
  // Changed after it was written: its checksum says so before anything else is read.
  try {
    model_controller(bad, "m.json");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("m.json: content_sha256: the content does not match", 0),
              0u)
        << e.what();
  }
  // With the checksum made again, the table itself is checked.
  seal_document(bad);
  try {
    model_controller(bad, "m.json");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("m.json: state.q", 0), 0u) << e.what();
  }
  // A version 1 model, from before checksums, still loads.
  nlohmann::json old = r.model;
  old.erase("content_sha256");
  old["version"] = 1;
  EXPECT_EQ(model_controller(old, "old.json")->to_json(), r.controller->to_json());
  old["version"] = 3;
  EXPECT_THROW(model_controller(old, "old.json"), input_error);
}

}  // namespace
}  // namespace gnp::control

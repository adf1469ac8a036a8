#include "sim/scenario.hpp"

#include <cstdio>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/physics/collision.hpp"
#include "sim/scenarios/test_set.hpp"

namespace gnp::sim {
namespace {

scenario_ptr make(const nlohmann::json& spec, const world_def& w = {}) {
  return scenario_registry().create(spec, "scenario", w);
}

double distance(const start_state& s) {
  return std::hypot(s.ball.x_m - s.robot.x_m, s.ball.y_m - s.robot.y_m);
}

TEST(Scenario, EveryRegisteredIdGivesValidStarts) {
  const std::vector<std::string> ids = scenario_registry().ids();
  for (const char* id : {"random", "near-wall", "close-to-wall-1", "close-to-wall-2",
                         "close-to-wall-3", "close-to-wall-4", "centre", "test-set"})
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
  for (const auto& id : ids) {
    if (id == "fixed" || id == "mixed" || id == "in-turn") continue;  // need parameters (below)
    const scenario_ptr sc = make(id);
    for (std::uint64_t i = 0; i < 50; ++i) {
      const start_state s = sc->start(7, i);
      EXPECT_NO_THROW(validate_start(s, world_def{}, id)) << id << " " << i;
      EXPECT_EQ(s.ball.vx_mps, 0.0);
      EXPECT_EQ(s.robot.left_mps, 0.0);
    }
  }
}

TEST(Scenario, StartsAreSeededAndIndependentOfOrder) {
  const scenario_ptr sc = make("random");
  const start_state a = sc->start(42, 17);
  sc->start(42, 3);
  const start_state b = sc->start(42, 17);
  EXPECT_EQ(a.robot.x_m, b.robot.x_m);
  EXPECT_EQ(a.ball.y_m, b.ball.y_m);
  EXPECT_NE(sc->start(43, 17).robot.x_m, a.robot.x_m);
  EXPECT_NE(sc->start(42, 18).robot.x_m, a.robot.x_m);
}

TEST(Scenario, RandomKeepsMarginsAndSeparation) {
  const scenario_ptr sc =
      make({{"id", "random"}, {"params", {{"margin_m", 0.1}, {"min_separation_m", 0.5}}}});
  const world_def w;
  for (std::uint64_t i = 0; i < 300; ++i) {
    const start_state s = sc->start(1, i);
    EXPECT_GE(distance(s), 0.5);
    const double reach = 0.0375 * std::sqrt(2.0) + 0.1;
    EXPECT_GE(s.robot.x_m, reach);
    EXPECT_LE(s.robot.x_m, w.field_width_m - reach);
    EXPECT_GE(s.robot.y_m, reach);
    EXPECT_LE(s.robot.y_m, w.field_height_m - reach);
    EXPECT_GE(s.ball.x_m, w.ball_radius_m + 0.1);
    EXPECT_LE(s.ball.y_m, w.field_height_m - w.ball_radius_m - 0.1);
  }
  // Respawns too.
  gnp::rng r(9);
  const start_state s = sc->start(1, 0);
  for (int i = 0; i < 300; ++i) {
    const ball_state b = sc->respawn(r, s.robot);
    EXPECT_GE(std::hypot(b.x_m - s.robot.x_m, b.y_m - s.robot.y_m), 0.5);
  }
}

TEST(Scenario, CloseToWallPutsTheBallWithinFiveCentimetresOfThatWall) {
  const world_def w;
  for (int k = 1; k <= 4; ++k) {
    const scenario_ptr sc = make("close-to-wall-" + std::to_string(k));
    gnp::rng r(k);
    for (std::uint64_t i = 0; i < 200; ++i) {
      const start_state s = sc->start(3, i);
      const ball_state respawned = sc->respawn(r, s.robot);
      for (const ball_state& b : {s.ball, respawned}) {
        const double d = k == 1   ? b.y_m
                         : k == 2 ? w.field_width_m - b.x_m
                         : k == 3 ? w.field_height_m - b.y_m
                                  : b.x_m;
        EXPECT_LE(d, 0.05) << k;
        EXPECT_GE(d, w.ball_radius_m) << k;  // touching at most, never inside
      }
      EXPECT_GE(distance(s), 0.3);
    }
  }
}

TEST(Scenario, NearWallCoversAllFourWalls) {
  const world_def w;
  const scenario_ptr sc = make("near-wall");
  std::set<int> seen;
  for (std::uint64_t i = 0; i < 200; ++i) {
    const start_state s = sc->start(5, i);
    const double d[4] = {s.ball.y_m, w.field_width_m - s.ball.x_m, w.field_height_m - s.ball.y_m,
                         s.ball.x_m};
    const int nearest = static_cast<int>(std::min_element(d, d + 4) - d);
    EXPECT_LE(d[nearest], 0.12);
    seen.insert(nearest + 1);
  }
  EXPECT_EQ(seen.size(), 4u);
}

TEST(Scenario, CentreHasTheBallAtTheCentre) {
  const scenario_ptr sc = make("centre");
  for (std::uint64_t i = 0; i < 50; ++i) {
    const start_state s = sc->start(2, i);
    EXPECT_EQ(s.ball.x_m, 0.75);
    EXPECT_EQ(s.ball.y_m, 0.65);
    EXPECT_GE(distance(s), 0.3);
  }
}

TEST(Scenario, TestSetIsFixedAndIndependentOfTheRunSeed) {
  const scenario_ptr sc = make("test-set");
  EXPECT_EQ(sc->distinct_starts(), 20u);
  std::set<double> xs;
  for (std::uint64_t i = 0; i < 20; ++i) {
    const start_state a = sc->start(1, i);
    const start_state b = sc->start(999, i);
    EXPECT_EQ(a.robot.x_m, b.robot.x_m);
    EXPECT_EQ(a.ball.x_m, b.ball.x_m);
    EXPECT_EQ(sc->start(1, i + 20).robot.heading_rad, a.robot.heading_rad);
    xs.insert(a.robot.x_m);
  }
  EXPECT_EQ(xs.size(), 20u);
  // The shipped list is pinned: a change to placement shows up here.
  const start_state first = sc->start(0, 0);
  const start_state again =
      test_set_scenario(world_def{}, 20, test_set_scenario::default_seed).start(0, 0);
  EXPECT_EQ(first.robot.x_m, again.robot.x_m);
  EXPECT_EQ(make({{"id", "test-set"}, {"params", {{"count", 5}}}})->distinct_starts(), 5u);
}

// Balls at wall 1 (y = 0) or at wall 3 (the opposite one).
nlohmann::json two_walls(double wall1_weight, double wall3_weight) {
  return {{"id", "mixed"},
          {"params",
           {{"parts",
             {{{"scenario", "close-to-wall-1"}, {"weight", wall1_weight}},
              {{"scenario", "close-to-wall-3"}, {"weight", wall3_weight}}}}}}};
}

bool at_wall_1(const ball_state& b) {
  return b.y_m <= 0.05;
}

TEST(Scenario, MixedDrawsStartsAndRespawnsFromItsPartsByWeight) {
  const scenario_ptr mixed = make(two_walls(1, 3));
  const scenario_ptr wall1 = make("close-to-wall-1"), wall3 = make("close-to-wall-3");
  int starts_at_1 = 0, respawns_at_1 = 0;
  constexpr int n = 4000;
  for (std::uint64_t i = 0; i < n; ++i) {
    const start_state s = mixed->start(11, i);
    EXPECT_NO_THROW(validate_start(s, world_def{}, "mixed"));
    // A start is its part's own start of that episode.
    const start_state own = at_wall_1(s.ball) ? wall1->start(11, i) : wall3->start(11, i);
    EXPECT_EQ(s.robot.x_m, own.robot.x_m) << i;
    EXPECT_EQ(s.ball.x_m, own.ball.x_m) << i;
    starts_at_1 += at_wall_1(s.ball);
    gnp::rng r = gnp::rng::stream(11, {i, gnp::tag("respawn")});
    respawns_at_1 += at_wall_1(mixed->respawn(r, s.robot));
  }
  // Weights 1:3: a quarter at wall 1 (binomial sd about 27 of 4000).
  EXPECT_NEAR(starts_at_1, n / 4, 120);
  EXPECT_NEAR(respawns_at_1, n / 4, 120);
  // Seeded by (seed, episode) alone, as every scenario.
  EXPECT_EQ(mixed->start(11, 17).ball.x_m, make(two_walls(1, 3))->start(11, 17).ball.x_m);
  EXPECT_EQ(mixed->distinct_starts(), 0u);
  // A part of weight 0 never comes up.
  const scenario_ptr only_3 = make(two_walls(0, 1));
  for (std::uint64_t i = 0; i < 200; ++i)
    EXPECT_FALSE(at_wall_1(only_3->start(3, i).ball)) << i;
}

/// "field: message" of the error building `spec` raises, or "accepted".
std::string where(const nlohmann::json& spec) {
  try {
    make(spec);
  } catch (const input_error& e) {
    return e.where() + ": " + e.what();
  }
  return "accepted";
}

TEST(Scenario, MixedRefusesBadPartsNamingTheField) {
  EXPECT_EQ(where("mixed").rfind("scenario.params.parts: ", 0), 0u) << where("mixed");
  EXPECT_EQ(where({{"id", "mixed"}, {"params", {{"parts", nlohmann::json::array()}}}})
                .rfind("scenario.params.parts: ", 0),
            0u);
  EXPECT_EQ(where(two_walls(0, 0)).rfind("scenario.params.parts: ", 0), 0u);
  EXPECT_EQ(where(two_walls(-1, 1)).rfind("scenario.params.parts[0].weight: ", 0), 0u);
  auto c = two_walls(1, 1);
  c["params"]["parts"][1]["scenario"] = "close-to-wall-5";
  EXPECT_EQ(where(c).rfind("scenario.params.parts[1].scenario.id: ", 0), 0u) << where(c);
  c["params"]["parts"][1]["scenario"] = two_walls(1, 1);
  EXPECT_EQ(where(c).rfind("scenario.params.parts[1].scenario: ", 0), 0u) << where(c);
  c["params"]["parts"][1] = {{"weight", 1}};
  EXPECT_EQ(where(c).rfind("scenario.params.parts[1].scenario: ", 0), 0u) << where(c);
}

nlohmann::json walls_in_turn(const nlohmann::json& parts) {
  return {{"id", "in-turn"}, {"params", {{"parts", parts}}}};
}

TEST(Scenario, InTurnGivesEachEpisodeWhollyToOnePartInTurn) {
  const scenario_ptr turn = make(walls_in_turn({"close-to-wall-1", "close-to-wall-3"}));
  const scenario_ptr wall1 = make("close-to-wall-1"), wall3 = make("close-to-wall-3");
  for (std::uint64_t i = 0; i < 40; ++i) {
    const scenario& part = turn->for_episode(5, i);
    const scenario& own = i % 2 == 0 ? *wall1 : *wall3;
    const start_state s = turn->start(5, i), expected = own.start(5, i);
    EXPECT_EQ(s.robot.x_m, expected.robot.x_m) << i;
    EXPECT_EQ(s.ball.x_m, expected.ball.x_m) << i;
    EXPECT_EQ(s.ball.y_m, expected.ball.y_m) << i;
    EXPECT_EQ(at_wall_1(s.ball), i % 2 == 0) << i;
    // Every respawn of the episode from its part: all balls at the same wall.
    gnp::rng r = gnp::rng::stream(5, {i, gnp::tag("respawn")});
    for (int k = 0; k < 10; ++k)
      EXPECT_EQ(at_wall_1(part.respawn(r, s.robot)), i % 2 == 0);
  }
  EXPECT_EQ(turn->distinct_starts(), 0u);
  // Outside an episode a respawn draws its part: both walls come up.
  gnp::rng r(9);
  int at_1 = 0;
  for (int k = 0; k < 400; ++k)
    at_1 += at_wall_1(turn->respawn(r, turn->start(5, 0).robot));
  EXPECT_GT(at_1, 100);
  EXPECT_LT(at_1, 300);
}

struct ball_wall_recorder final : step_observer {
  std::uint64_t respawns = 0;
  std::uint64_t at_wall_1 = 0;
  void on_step(const observation&, const command&, const observation& after) override {
    if (!after.events.ball_respawned) return;
    ++respawns;
    at_wall_1 += after.ball_y_m <= 0.05;
  }
};

TEST(Scenario, InTurnEpisodesRunOnTheirPartInTheEpisodeRunner) {
  // The runner asks for the episode's part, so every ball of episode i lies at its part's wall.
  const scenario_ptr turn = make(walls_in_turn({"close-to-wall-1", "close-to-wall-3"}));
  episode_options o;
  o.steps = 900;
  episode_runner runner(world_def{}, o);
  const controller_ptr pursuit = controller_registry().create("pursue", "controller");
  for (std::uint64_t i = 0; i < 4; ++i) {
    ball_wall_recorder rec;
    episode_hooks hooks;
    hooks.observer = &rec;
    const episode_metrics m = runner.run(*turn, *pursuit, 2, i, hooks);
    ASSERT_GT(m.balls_reached, 2u) << i;
    EXPECT_EQ(rec.respawns, m.balls_reached) << i;
    EXPECT_EQ(rec.at_wall_1, i % 2 == 0 ? rec.respawns : 0u) << i;
  }
}

TEST(Scenario, InTurnRefusesBadPartsNamingTheField) {
  EXPECT_EQ(where("in-turn").rfind("scenario.params.parts: ", 0), 0u) << where("in-turn");
  EXPECT_EQ(where(walls_in_turn(nlohmann::json::array())).rfind("scenario.params.parts: ", 0), 0u);
  EXPECT_EQ(where(walls_in_turn({"near-wall", "close-to-wall-5"}))
                .rfind("scenario.params.parts[1].id: ", 0),
            0u)
      << where(walls_in_turn({"near-wall", "close-to-wall-5"}));
  EXPECT_EQ(where(walls_in_turn({"random", walls_in_turn({"random"})}))
                .rfind("scenario.params.parts[1]: ", 0),
            0u);
  EXPECT_EQ(where(walls_in_turn({{{"id", "near-wall"}, {"params", {{"max_distance_m", 0.01}}}}}))
                .rfind("scenario.params.parts[0].params.max_distance_m: ", 0),
            0u)
      << where(walls_in_turn({{{"id", "near-wall"}, {"params", {{"max_distance_m", 0.01}}}}}));
}

TEST(Scenario, BadParametersNameTheField) {
  try {
    make({{"id", "random"}, {"params", {{"margin_m", 0.7}}}});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "scenario.params.margin_m");
  }
  try {
    make({{"id", "close-to-wall-2"}, {"params", {{"max_distance_m", 0.01}}}});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "scenario.params.max_distance_m");
  }
  try {
    make("close-to-wall-5");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "scenario.id");
  }
}

nlohmann::json good_start() {
  return {{"robot", {{"x_m", 0.4}, {"y_m", 0.65}, {"heading_deg", 90}}},
          {"ball", {{"x_m", 1.1}, {"y_m", 0.65}, {"vx_mps", -0.2}}}};
}

std::string start_error(const nlohmann::json& j) {
  try {
    start_from_json(j, world_def{}, "start");
  } catch (const input_error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, StartFromJson) {
  const start_state s = start_from_json(good_start(), world_def{}, "start");
  EXPECT_EQ(s.robot.x_m, 0.4);
  EXPECT_NEAR(s.robot.heading_rad, pi / 2.0, 1e-15);
  EXPECT_EQ(s.ball.vx_mps, -0.2);
  EXPECT_EQ(s.ball.vy_mps, 0.0);
  const start_state back = start_from_json(to_json(s), world_def{}, "start");
  EXPECT_EQ(back.robot.y_m, s.robot.y_m);
  EXPECT_NEAR(back.robot.heading_rad, s.robot.heading_rad, 1e-15);
}

TEST(Scenario, StartErrorsNameTheField) {
  nlohmann::json j = good_start();
  j["robot"].erase("x_m");
  EXPECT_EQ(start_error(j), "start.robot.x_m: is required");
  j = good_start();
  j["ball"]["y_m"] = "high";
  EXPECT_EQ(start_error(j).rfind("start.ball.y_m: must be a number", 0), 0u);
  j = good_start();
  j["robot"]["x_m"] = 0.02;  // body through wall 4
  EXPECT_NE(start_error(j).find("start.robot: the robot at (0.02, 0.65) crosses wall 4"),
            std::string::npos)
      << start_error(j);
  j = good_start();
  j["ball"]["y_m"] = 1.29;
  EXPECT_NE(start_error(j).find("start.ball: the ball at (1.1, 1.29) crosses wall 3"),
            std::string::npos);
  j = good_start();
  j["ball"]["x_m"] = 0.43;
  EXPECT_NE(start_error(j).find("overlaps the robot"), std::string::npos);
  j = good_start();
  j["robot"]["z_m"] = 1;
  EXPECT_EQ(start_error(j).rfind("start.robot.z_m: unknown key", 0), 0u);
  EXPECT_EQ(start_error(nlohmann::json::array()).rfind("start: must be an object", 0), 0u);
}

TEST(Scenario, StartFiles) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/gnp_sim_start_good.json";
  const std::string bad = dir + "/gnp_sim_start_bad.json";
  const std::string broken = dir + "/gnp_sim_start_broken.json";
  std::ofstream(good) << good_start().dump();
  nlohmann::json b = good_start();
  b["robot"]["y_m"] = -1;
  std::ofstream(bad) << b.dump();
  std::ofstream(broken) << "{\"robot\": ";
  EXPECT_EQ(load_start_file(good, world_def{}).ball.x_m, 1.1);
  try {
    load_start_file(bad, world_def{});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), bad);
    EXPECT_NE(std::string(e.what()).find(": robot: the robot at"), std::string::npos) << e.what();
  }
  try {
    load_start_file(broken, world_def{});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
  try {
    load_start_file(dir + "/gnp_no_such_start.json", world_def{});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  // The `fixed` scenario takes the same JSON.
  const scenario_ptr sc = make({{"id", "fixed"}, {"params", {{"start", good_start()}}}});
  EXPECT_EQ(sc->start(1, 5).robot.x_m, 0.4);
  try {
    make({{"id", "fixed"}, {"params", {{"start", b}}}});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "scenario.params.start.robot");
  }
  std::remove(good.c_str());
  std::remove(bad.c_str());
  std::remove(broken.c_str());
}

}  // namespace
}  // namespace gnp::sim

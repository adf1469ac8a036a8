#include "fitness/functions/combined.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace gnp::fitness {
namespace {

class combined_forwarder final : public sim::step_observer {
 public:
  explicit combined_forwarder(std::vector<fitness_function*> fs) : m_fs(std::move(fs)) {}
  void on_step(const sim::observation& before, const sim::command& cmd,
               const sim::observation& after) override {
    for (fitness_function* f : m_fs)
      f->observe(before, cmd, after);
  }

 private:
  std::vector<fitness_function*> m_fs;
};

// Scores `episodes` simulator episodes of a controller (600 steps, 10 s) with each function.
std::vector<std::vector<episode_score>> simulate(const std::vector<fitness_function*>& fs,
                                                 const nlohmann::json& controller,
                                                 const char* scenario, std::uint64_t episodes) {
  static const sim::world_def world;
  sim::episode_options options;
  options.steps = 600;
  sim::episode_runner runner(world, options);
  combined_forwarder fwd(fs);
  sim::episode_hooks hooks;
  hooks.observer = &fwd;
  const auto sc = sim::scenario_registry().create(scenario, "scenario", world);
  const auto ctrl = sim::controller_registry().create(controller, "controller");
  std::vector<std::vector<episode_score>> out(fs.size());
  for (std::uint64_t e = 0; e < episodes; ++e) {
    for (auto* f : fs)
      f->begin();
    runner.run(*sc, *ctrl, 77, e, hooks);
    for (std::size_t k = 0; k < fs.size(); ++k)
      out[k].push_back(fs[k]->finish());
  }
  return out;
}

double mean_score(const std::vector<episode_score>& s) {
  double sum = 0.0;
  for (const auto& e : s)
    sum += e.score;
  return sum / static_cast<double>(s.size());
}

fitness_function_ptr make_combined(const nlohmann::json& params) {
  return fitness_function_registry().create({{"id", "combined"}, {"params", params}}, "f");
}

std::string combined_error_of(const nlohmann::json& params) {
  try {
    make_combined(params);
  } catch (const input_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Combined, DefaultsArePursuitWallsAndSpeed) {
  const nlohmann::json r = fitness_function_registry().resolve("combined", "f");
  const nlohmann::json& parts = r.at("params").at("parts");
  ASSERT_EQ(parts.size(), 3u);
  const std::vector<std::string> ids{"ball-pursuit-fuzzy", "wall-avoidance", "speed-control"};
  const std::vector<std::string> names{"pursuit", "walls", "speed"};
  const std::vector<double> weights{1.0, 1.0, 0.5};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(parts[k].at("fitness").at("id"), ids[k]);
    // The nested defaults are resolved too, so a run's config names every one.
    EXPECT_TRUE(parts[k].at("fitness").at("params").is_object());
    EXPECT_EQ(parts[k].at("name"), names[k]);
    EXPECT_EQ(parts[k].at("weight"), weights[k]);
  }
  EXPECT_EQ(r.at("params").at("mode"), "weighted");
  const auto f = fitness_function_registry().create("combined", "f");
  const std::vector<std::string> obj = f->objective_names();
  ASSERT_GE(obj.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(obj.begin(), obj.begin() + 4),
            (std::vector<std::string>{"pursuit", "walls", "speed", "pursuit.mean_step_score"}));
  EXPECT_EQ(obj.back(), "speed.sign_changes_per_s");
}

TEST(Combined, WeightedScoreIsTheWeightedSumOfThePartScores) {
  auto c =
      make_combined({{"parts",
                      {{{"fitness", "ball-pursuit-fuzzy"}, {"weight", 2.0}},
                       {{"fitness", {{"id", "wall-avoidance"}, {"params", {{"close_m", 0.1}}}}},
                        {"weight", -1.5},
                        {"name", "walls"}}}}});
  auto p = fitness_function_registry().create("ball-pursuit-fuzzy", "f");
  auto w = fitness_function_registry().create(
      {{"id", "wall-avoidance"}, {"params", {{"close_m", 0.1}}}}, "f");
  EXPECT_EQ(c->objective_names()[0], "ball_pursuit_fuzzy");  // the id, as an identifier
  const auto r = simulate({c.get(), p.get(), w.get()}, "pursue", "near-wall", 4);
  for (std::size_t e = 0; e < 4; ++e) {
    const episode_score& sc = r[0][e];
    EXPECT_DOUBLE_EQ(sc.score, 2.0 * r[1][e].score - 1.5 * r[2][e].score);
    std::vector<double> expected{r[1][e].score, r[2][e].score};
    expected.insert(expected.end(), r[1][e].objectives.begin(), r[1][e].objectives.end());
    expected.insert(expected.end(), r[2][e].objectives.begin(), r[2][e].objectives.end());
    ASSERT_EQ(sc.objectives.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k)
      EXPECT_DOUBLE_EQ(sc.objectives[k], expected[k]) << k;
  }
}

TEST(Combined, DefaultsPreferReachingBallsAndPunishStandingStill) {
  auto c = fitness_function_registry().create("combined", "f");
  for (const char* scenario : {"random", "near-wall"}) {
    const double pursue = mean_score(simulate({c.get()}, "pursue", scenario, 5)[0]);
    const double idle = mean_score(simulate({c.get()}, "idle", scenario, 5)[0]);
    const double random = mean_score(simulate({c.get()}, "random", scenario, 5)[0]);
    // At most walls 1 + pursuit 0.25 (facing the ball, not moving) + speed 0.
    EXPECT_LT(idle, 1.25) << scenario;
    EXPECT_GT(pursue, 4.0 * idle) << scenario;
    EXPECT_GT(pursue, 4.0 * random) << scenario;
  }
}

TEST(Combined, FuzzyModeFeedsTheWeightedPartScoresToTheSystem) {
  // configs/fuzzy/fitness_combined.fll: the walls score gates pursuit + speed between full and
  // half credit.
  auto fz = make_combined({{"mode", "fuzzy"}});
  auto wt = fitness_function_registry().create("combined", "f");
  EXPECT_EQ(fz->objective_names(), wt->objective_names());
  for (const char* ctrl : {"pursue", "random"}) {
    const auto r = simulate({fz.get(), wt.get()}, ctrl, "near-wall", 4);
    for (std::size_t e = 0; e < 4; ++e) {
      const auto& o = r[1][e].objectives;
      EXPECT_EQ(r[0][e].objectives, o);
      const double credit = 1.0 * o[0] + 0.5 * o[2];
      const double walls = o[1];
      const double clear = std::clamp((walls - 0.2) / 0.7, 0.0, 1.0);
      const double bad = std::clamp((0.9 - walls) / 0.7, 0.0, 1.0);
      EXPECT_NEAR(r[0][e].score, (clear * credit + bad * 0.5 * credit) / (clear + bad), 1e-9)
          << ctrl << " episode " << e << " walls " << walls;
    }
  }
  // Clones of a fuzzy combination keep the system.
  auto copy = fz->clone();
  EXPECT_EQ(simulate({copy.get()}, "pursue", "random", 2)[0][1].score,
            simulate({fz.get()}, "pursue", "random", 2)[0][1].score);
}

TEST(Combined, CombinationsNest) {
  const auto inner = nlohmann::json{
      {"id", "combined"},
      {"params", {{"parts", {{{"fitness", "wall-avoidance"}}, {{"fitness", "speed-control"}}}}}}};
  auto c = make_combined({{"parts", {{{"fitness", inner}, {"name", "safe"}, {"weight", 3.0}}}}});
  auto i = fitness_function_registry().create(inner, "f");
  const auto r = simulate({c.get(), i.get()}, "random", "near-wall", 2);
  EXPECT_DOUBLE_EQ(r[0][1].score, 3.0 * r[1][1].score);
  EXPECT_EQ(c->objective_names()[1], "safe.wall_avoidance");
  EXPECT_EQ(c->objective_names()[3], "safe.wall_avoidance.wall_contacts");
}

TEST(Combined, BadPartsAreRefusedNamingTheField) {
  auto has = [](const std::string& error, const std::string& what) {
    return error.find(what) != std::string::npos;
  };
  const nlohmann::json ok = {{"fitness", "speed-control"}};
  EXPECT_TRUE(
      has(combined_error_of({{"parts", {ok, {{"fitness", "speed-control"}, {"wieght", 1}}}}}),
          "f.params.parts[1].wieght"));
  EXPECT_TRUE(has(combined_error_of({{"parts", {{{"fitness", "sped_control"}}}}}),
                  "f.params.parts[0].fitness.id"));
  EXPECT_TRUE(
      has(combined_error_of(
              {{"parts",
                {{{"fitness", {{"id", "wall-avoidance"}, {"params", {{"close_m", -1.0}}}}}}}}}),
          "f.params.parts[0].fitness.params.close_m"));
  EXPECT_TRUE(
      has(combined_error_of({{"parts", {{{"weight", 1.0}}}}}), "f.params.parts[0].fitness"));
  EXPECT_TRUE(has(combined_error_of({{"parts", {ok, ok}}}), "f.params.parts[1].name: duplicate"));
  EXPECT_TRUE(has(combined_error_of({{"parts", {{{"fitness", "speed-control"}, {"name", "a.b"}}}}}),
                  "f.params.parts[0].name"));
  EXPECT_TRUE(
      has(combined_error_of({{"parts", nlohmann::json::array()}}), "f.params.parts: must be"));
  EXPECT_TRUE(has(combined_error_of({{"parts", "speed-control"}}), "f.params.parts: must be"));
  EXPECT_TRUE(has(combined_error_of({{"mode", "sum"}}), "f.params.mode"));
  // Fuzzy mode: parts and the system's inputs must match by name.
  const nlohmann::json three = {{{"fitness", "ball-pursuit-fuzzy"}, {"name", "pursuit"}},
                                {{"fitness", "wall-avoidance"}, {"name", "walls"}},
                                {{"fitness", "speed-control"}, {"name", "velocity"}}};
  EXPECT_TRUE(has(combined_error_of({{"mode", "fuzzy"}, {"parts", three}}),
                  "f.params.parts[2].name: no input variable 'velocity'"));
  const nlohmann::json two = {three[0], three[1]};
  EXPECT_TRUE(has(combined_error_of({{"mode", "fuzzy"}, {"parts", two}}),
                  "f.params.parts: input variable 'speed'"));
  EXPECT_TRUE(has(combined_error_of({{"mode", "fuzzy"}, {"output", "total"}}), "f.params.output"));
  EXPECT_TRUE(
      has(combined_error_of({{"mode", "fuzzy"}, {"file", "no/such.fll"}}), "f.params.file"));
  // Weighted mode does not read the file.
  EXPECT_EQ(combined_error_of({{"file", "no/such.fll"}}), "no error");
}

}  // namespace
}  // namespace gnp::fitness

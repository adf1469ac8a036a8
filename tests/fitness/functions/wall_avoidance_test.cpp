#include "fitness/functions/wall_avoidance.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp::fitness {
namespace {

struct wall_step {
  double clearance_m;
  bool contact;
};

episode_score run_wall(fitness_function& f, const std::vector<wall_step>& steps) {
  f.begin();
  sim::observation before;
  before.wall_clearance_m = 0.5;
  for (const wall_step& s : steps) {
    sim::observation after = before;
    after.step += 1;
    after.wall_clearance_m = s.clearance_m;
    after.events.wall_contact = s.contact;
    f.observe(before, {}, after);
    before = after;
  }
  return f.finish();
}

fitness_function_ptr make_wall(const nlohmann::json& params = nlohmann::json::object()) {
  return fitness_function_registry().create({{"id", "wall-avoidance"}, {"params", params}}, "f");
}

TEST(WallAvoidance, ClearEpisodeScoresOneAndContactsLowerIt) {
  auto f = make_wall();
  const std::vector<wall_step> clear(10, {0.3, false});
  EXPECT_DOUBLE_EQ(run_wall(*f, clear).score, 1.0);
  std::vector<wall_step> touched = clear;
  touched[4] = {0.0, true};
  const episode_score t = run_wall(*f, touched);
  // f_close = f_contact = 1/10, one onset.
  EXPECT_DOUBLE_EQ(t.score, (1.0 - (0.1 + 0.1) / 2.0) / (1.0 + 0.2));
  EXPECT_DOUBLE_EQ(t.objectives[0], 1.0);
  EXPECT_DOUBLE_EQ(t.objectives[1], 0.1);
  EXPECT_DOUBLE_EQ(t.objectives[2], 0.1);
  EXPECT_LT(t.score, 1.0);
}

TEST(WallAvoidance, OnsetsCountSeparateContactsAndClosenessCosts) {
  auto f = make_wall();
  std::vector<wall_step> one_long(10, {0.3, false}), two_short(10, {0.3, false});
  one_long[2] = one_long[3] = {0.0, true};
  two_short[2] = two_short[6] = {0.0, true};
  const episode_score a = run_wall(*f, one_long), b = run_wall(*f, two_short);
  EXPECT_DOUBLE_EQ(a.objectives[0], 1.0);
  EXPECT_DOUBLE_EQ(b.objectives[0], 2.0);
  EXPECT_LT(b.score, a.score);
  // Close to a wall without touching it: the clearance limit is strict.
  std::vector<wall_step> close(10, {0.3, false});
  close[0] = {0.049, false};
  close[1] = {0.05, false};
  const episode_score c = run_wall(*f, close);
  EXPECT_DOUBLE_EQ(c.objectives[2], 0.1);
  EXPECT_DOUBLE_EQ(c.score, 1.0 - 0.1 / 2.0);
  // A larger close_m counts both steps; a zero close weight ignores closeness.
  EXPECT_DOUBLE_EQ(run_wall(*make_wall({{"close_m", 0.06}}), close).objectives[2], 0.2);
  EXPECT_DOUBLE_EQ(run_wall(*make_wall({{"close_weight", 0.0}}), close).score, 1.0);
}

TEST(WallAvoidance, ScoreStaysInTheUnitInterval) {
  auto f = make_wall({{"contact_penalty", 5.0}});
  const episode_score worst = run_wall(*f, std::vector<wall_step>(20, {0.0, true}));
  EXPECT_DOUBLE_EQ(worst.score, 0.0);
  f->begin();
  EXPECT_DOUBLE_EQ(f->finish().score, 1.0);
  EXPECT_THROW(make_wall({{"close_m", 0.0}}), input_error);
  EXPECT_THROW(make_wall({{"contact_penalty", -1.0}}), input_error);
}

}  // namespace
}  // namespace gnp::fitness

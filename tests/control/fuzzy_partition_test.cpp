#include "control/fuzzy_partition.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "control/action_set.hpp"
#include "control/shipped_systems.hpp"
#include "core/error.hpp"
#include "fuzzy/fll.hpp"
#include "test_util.hpp"

namespace gnp::control {
namespace {

TEST(FuzzyPartition, MultiPartitionIsAProductGridOfUnitSum) {
  fuzzy_partition p(load_fuzzy_system("configs/fuzzy/rl-multi.fll"), "rl-multi.fll");
  ASSERT_EQ(p.inputs(), 3u);
  EXPECT_EQ(p.rules(), p.terms(0) * p.terms(1) * p.terms(2));
  EXPECT_EQ(p.terms(0), 7u);
  std::vector<double> w(p.rules());
  for (double a = -180.0; a <= 180.0; a += 13.0) {
    sim::observation o = test::ball_at(a, 0.5);
    o.wall_angle_deg = -a / 2;
    o.wall_distance_m = 0.02 + (a + 180.0) / 1000.0;
    p.firing(o, w);
    double sum = 0.0;
    std::size_t best = 0;
    for (std::size_t r = 0; r < w.size(); ++r) {
      EXPECT_GE(w[r], 0.0);
      sum += w[r];
      if (w[r] > w[best]) best = r;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << a;
    EXPECT_EQ(p.winner(o), best) << a;  // a product of per-input winners is the strongest rule
  }
}

TEST(FuzzyPartition, ActiveListsExactlyTheFiringRulesInAscendingOrder) {
  fuzzy_partition p(load_fuzzy_system("configs/fuzzy/rl-multi.fll"), "rl-multi.fll");
  std::vector<double> w(p.rules(), 7.0);  // stale values must not survive
  for (double a = -180.0; a <= 180.0; a += 7.0) {
    sim::observation o = test::ball_at(a, 0.5);
    o.wall_angle_deg = a / 3;
    o.wall_distance_m = 0.01 + (a + 180.0) / 700.0;
    p.firing(o, w);
    std::vector<std::size_t> positive;
    for (std::size_t r = 0; r < w.size(); ++r)
      if (w[r] > 0.0) positive.push_back(r);
    const auto active = p.active();
    EXPECT_EQ(std::vector<std::size_t>(active.begin(), active.end()), positive) << a;
    EXPECT_LE(active.size(), 8U) << a;  // two terms at most per input
  }
}

TEST(FuzzyPartition, NamesRulesRowMajor) {
  fuzzy_partition p(load_fuzzy_system("configs/fuzzy/rl-pursuit-distance.fll"), "f");
  EXPECT_EQ(p.rule_name(0), "ball_angle is NL and ball_distance is N");
  EXPECT_EQ(p.rule_name(1), "ball_angle is NL and ball_distance is M");
  EXPECT_EQ(p.rule_name(p.rules() - 1), "ball_angle is PL and ball_distance is F");
  EXPECT_EQ(p.winner(test::ball_at(0.0, 2.0)), 3 * 3 + 2u);  // ZE, F
}

TEST(FuzzyPartition, RefusesUncoveredRangesAndUnknownSensors) {
  fuzzy::system s = load_fuzzy_system("configs/fuzzy/rl-pursuit.fll");
  fuzzy::system gap = s;
  gap.inputs[0].terms.erase(gap.inputs[0].terms.begin() + 3);  // no ZE
  try {
    fuzzy_partition p(gap, "gap.fll");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("gap.fll: InputVariable ball_angle: no term covers"),
              std::string::npos)
        << e.what();
  }
  fuzzy::system unknown = s;
  unknown.inputs[0].name = "ballangle";
  EXPECT_THROW(fuzzy_partition(unknown, "u.fll"), input_error);
}

TEST(ActionSet, ReadsConstantTermsAsCandidatesSteeringFastest) {
  const auto a = action_set::parse(load_fuzzy_system("configs/fuzzy/rl-avoid.fll"), "f");
  ASSERT_TRUE(a.has_speed());
  EXPECT_EQ(a.size(), a.steering_deg.size() * a.speed_mps.size());
  EXPECT_EQ(a.steering(1), a.steering_deg[1]);
  EXPECT_EQ(a.speed(a.steering_deg.size(), 0.5), a.speed_mps[1]);
  EXPECT_EQ(a.name(a.steering_deg.size() + 1),
            "steering " + a.steering_names[1] + ", speed " + a.speed_names[1]);
  const auto b = action_set::parse(load_fuzzy_system("configs/fuzzy/rl-pursuit.fll"), "f");
  EXPECT_FALSE(b.has_speed());
  EXPECT_EQ(b.speed(3, 0.7), 0.7);
  EXPECT_THROW(action_set::parse(load_fuzzy_system("configs/fuzzy/flc-pursuit.fll"), "f"),
               input_error);  // Triangle terms are not candidate actions
}

}  // namespace
}  // namespace gnp::control

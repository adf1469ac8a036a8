#include "compare/report.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gnp::compare {
namespace {

using nlohmann::json;

compare_config two_methods() {
  const json j = json::parse(R"({
    "scoring": {"problem": {"id": "soccer", "params": {"episodes": 2}}},
    "test": {"scenarios": ["test-set"], "traces": []},
    "reference": "b",
    "methods": [{"name": "a", "kind": "controller", "controller": "flc-pursuit"},
                {"name": "b", "kind": "controller", "controller": "pursue"}]})");
  return compare_config::from_json(j, "c.json");
}

suite_results results_of(const std::vector<double>& a, const std::vector<double>& b) {
  suite_results out(2);
  for (std::size_t m = 0; m < 2; ++m)
    for (const double x : m == 0 ? a : b) {
      seed_result r;
      r.scopes.emplace_back("all", std::vector<double>(compare_metrics().size(), x));
      r.scopes.emplace_back("test-set", std::vector<double>(compare_metrics().size(), 2 * x));
      out[m].push_back(r);
    }
  return out;
}

TEST(CompareMetrics, BallsPerMinuteFromThePerEpisodeMeans) {
  const json scope = {{"fitness", 0.5},
                      {"metrics",
                       {{"time_s", 15.0},
                        {"balls_reached", 2.5},
                        {"mean_abs_ball_angle_deg", 30.0},
                        {"mean_time_to_reach_s", nullptr},
                        {"wall_contacts", 1.0},
                        {"close_to_wall_steps", 12.0},
                        {"mean_speed_mps", 0.4}}}};
  const json cost = {{"evaluations", 100}, {"simulated_steps", 9000}};
  const std::vector<double> v = scope_values(scope, cost);
  ASSERT_EQ(v.size(), compare_metrics().size());
  EXPECT_DOUBLE_EQ(v[0], 10.0);
  EXPECT_DOUBLE_EQ(v[1], 30.0);
  EXPECT_TRUE(std::isnan(v[2]));
  EXPECT_DOUBLE_EQ(v[6], 0.5);
  EXPECT_DOUBLE_EQ(v[7], 100.0);
  EXPECT_DOUBLE_EQ(v[8], 9000.0);
  EXPECT_FALSE(compare_metrics()[7].tested);
  EXPECT_TRUE(compare_metrics()[6].tested);
}

TEST(CompareSummary, OneRowPerMethodAndScopeWithMeansIntervalsAndTheReferenceComparison) {
  const compare_config c = two_methods();
  const suite_results results = results_of({1.0, 3.0}, {5.0, 6.0});
  const significance sig = compute_significance(c, results);
  const std::string csv = summary_csv(c, results, sig);
  EXPECT_EQ(csv.rfind("method,kind,scope,seeds,balls_per_minute_mean,balls_per_minute_ci95,", 0),
            0u)
      << csv;
  EXPECT_NE(csv.find(",fitness_welch_p,fitness_welch_p_holm,fitness_mwu_p,fitness_mwu_p_holm,"
                     "fitness_cliffs_delta"),
            std::string::npos);
  EXPECT_NE(csv.find("\na,controller,all,2,2,12.706"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\na,controller,test-set,2,4,25.41"), std::string::npos) << csv;
  // a's every value is below b's: Cliff's delta -1; b is the reference, its row has none.
  const std::size_t row = csv.find("\na,controller,all,");
  const std::string a_all = csv.substr(row + 1, csv.find('\n', row + 1) - row - 1);
  EXPECT_EQ(a_all.substr(a_all.size() - 3), ",-1") << a_all;
  const std::size_t ref = csv.find("\nb,controller,all,");
  const std::string b_all = csv.substr(ref + 1, csv.find('\n', ref + 1) - ref - 1);
  EXPECT_EQ(b_all.substr(b_all.size() - 5), ",,,,,") << b_all;
}

TEST(CompareSignificance, TheFamilyIsTheReferenceAgainstEveryMethodThenThePairs) {
  const json j = json::parse(R"({
    "scoring": {"problem": {"id": "soccer"}}, "reference": "r",
    "pairs": [["x", "y"], ["x", "r"], ["r", "y"]],
    "methods": [{"name": "x", "kind": "controller", "controller": "pursue"},
                {"name": "r", "kind": "controller", "controller": "pursue"},
                {"name": "y", "kind": "controller", "controller": "pursue"}]})");
  const auto family = comparison_family(compare_config::from_json(j, "c.json"));
  ASSERT_EQ(family.size(), 3u);  // x-r, y-r, then x-y (the other pairs are already there)
  EXPECT_EQ(family[0].a, 0u);
  EXPECT_EQ(family[0].b, 1u);
  EXPECT_TRUE(family[0].against_reference);
  EXPECT_EQ(family[1].a, 2u);
  EXPECT_EQ(family[2].a, 0u);
  EXPECT_EQ(family[2].b, 2u);
  EXPECT_FALSE(family[2].against_reference);
}

TEST(CompareSignificance, HolmCorrectsOverTheFamilyAndNaNValuesAreLeftOut) {
  const compare_config c = two_methods();
  suite_results results = results_of({1.0, 2.0, 3.0}, {4.0, 5.0, 6.5});
  results[0][1].scopes[0].second[6] = std::nan("");
  const significance sig = compute_significance(c, results);
  ASSERT_EQ(sig.family.size(), 1u);
  const std::size_t fitness = 6;  // the tested metrics are the first seven
  const comparison_cell& x = sig.cells[0][fitness][0];
  EXPECT_EQ(x.n_a, 2u);
  EXPECT_EQ(x.n_b, 3u);
  EXPECT_DOUBLE_EQ(x.mean_a, 2.0);
  EXPECT_EQ(x.welch_holm, x.welch.p);  // a family of one
  EXPECT_DOUBLE_EQ(x.cliffs_delta, -1.0);
  EXPECT_EQ(x.u.method, u_method::exact);
  EXPECT_DOUBLE_EQ(x.u.p, 0.2);  // 2 of C(5, 2) arrangements are as extreme
}

}  // namespace
}  // namespace gnp::compare

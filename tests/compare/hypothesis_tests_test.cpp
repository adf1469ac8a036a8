#include "compare/hypothesis_tests.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/json_io.hpp"

namespace gnp::compare {
namespace {

using nlohmann::json;

const std::string script =
    std::string(GNP_SOURCE_DIR) + "/tests/compare/hypothesis_tests_reference.py";
const std::string committed =
    std::string(GNP_SOURCE_DIR) + "/tests/compare/data/hypothesis_tests_reference.json";

bool have_scipy() {
  return std::system("/usr/bin/python3 -c 'import scipy' >/dev/null 2>&1") == 0;
}

// SciPy's values: computed now when SciPy is installed (and the committed copy checked against
// them), else the committed copy.
const json& reference() {
  static const json ref = [] {
    const json saved = read_json_file(committed);
    if (!have_scipy()) {
      std::cerr << "SciPy missing (apt-get install -y python3-scipy): using " << committed << "\n";
      return saved;
    }
    const auto out = std::filesystem::temp_directory_path() /
                     ("gnp-scipy-reference-" + std::to_string(::getpid()) + ".json");
    const std::string command = "/usr/bin/python3 " + script + " " + out.string() + " 2>/dev/null";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
    const json fresh = read_json_file(out);
    std::filesystem::remove(out);
    return fresh;
  }();
  return ref;
}

std::vector<double> values(const json& j) {
  std::vector<double> v;
  for (const auto& x : j)
    v.push_back(x.is_null() ? std::nan("") : x.get<double>());
  return v;
}

void expect_near(double got, const json& want, const std::string& what) {
  if (want.is_null()) {
    EXPECT_TRUE(std::isnan(got)) << what << ": got " << got << ", SciPy gives nan";
  } else {
    EXPECT_NEAR(got, want.get<double>(), 1e-9) << what;
  }
}

TEST(HypothesisTests, MatchSciPyOnFixedData) {
  const json& ref = reference();
  ASSERT_GE(ref.at("cases").size(), 10u);
  for (const auto& c : ref.at("cases")) {
    const std::string name = c.at("name").get<std::string>();
    const auto x = values(c.at("x")), y = values(c.at("y"));
    const welch_result t = welch_t_test(x, y);
    expect_near(t.t, c.at("welch_t"), name + " welch t");
    expect_near(t.p, c.at("welch_p"), name + " welch p");
    const mann_whitney_result u = mann_whitney_u(x, y);
    expect_near(u.u1, c.at("u1"), name + " U1");
    expect_near(u.p, c.at("u_p"), name + " Mann-Whitney p");
    expect_near(cliffs_delta(x, y), c.at("cliffs_delta"), name + " Cliff's delta");
  }
  for (const auto& h : ref.at("holm")) {
    const auto adjusted = holm_adjust(values(h.at("p")));
    ASSERT_EQ(adjusted.size(), h.at("adjusted").size());
    for (std::size_t i = 0; i < adjusted.size(); ++i)
      expect_near(adjusted[i], h.at("adjusted")[i], "holm " + h.at("p").dump());
  }
}

TEST(HypothesisTests, TheCommittedReferenceIsSciPysOutput) {
  if (!have_scipy()) GTEST_SKIP() << "SciPy missing (apt-get install -y python3-scipy)";
  const json saved = read_json_file(committed);
  const json& fresh = reference();
  ASSERT_EQ(saved.at("cases").size(), fresh.at("cases").size());
  for (std::size_t i = 0; i < saved.at("cases").size(); ++i)
    for (const char* k : {"welch_t", "welch_p", "u1", "u_p", "cliffs_delta"}) {
      const json& a = saved.at("cases")[i].at(k);
      const json& b = fresh.at("cases")[i].at(k);
      ASSERT_EQ(a.is_null(), b.is_null()) << k;
      if (!a.is_null()) {
        EXPECT_NEAR(a.get<double>(), b.get<double>(), 1e-12) << k;
      }
    }
  EXPECT_EQ(saved.at("holm"), fresh.at("holm"));
}

TEST(HypothesisTests, BothMannWhitneyPathsAreTaken) {
  // At most 8 values on one side and no ties: exact; 10 and 10: the normal approximation.
  EXPECT_EQ(mann_whitney_u({1, 2, 3}, {4, 5, 6, 7, 8, 9, 10, 11, 12, 13}).method, u_method::exact);
  EXPECT_EQ(mann_whitney_u({1, 2, 2}, {4, 5}).method, u_method::asymptotic);
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) {
    a.push_back(i);
    b.push_back(i + 0.5);
  }
  EXPECT_EQ(mann_whitney_u(a, b).method, u_method::asymptotic);
  // Complete separation of 3 and 3: the smallest two-sided exact p, 2 / C(6, 3).
  EXPECT_DOUBLE_EQ(mann_whitney_u({4, 5, 6}, {1, 2, 3}).p, 0.1);
  EXPECT_DOUBLE_EQ(mann_whitney_exact_sf(3, 3, 9), 0.05);
  EXPECT_DOUBLE_EQ(mann_whitney_exact_sf(3, 3, 0), 1.0);
}

TEST(HypothesisTests, UndefinedResultsAreNaN) {
  EXPECT_TRUE(std::isnan(welch_t_test({1.0}, {2.0, 3.0}).p));
  EXPECT_TRUE(std::isnan(welch_t_test({2.0, 2.0}, {2.0, 2.0}).p));
  EXPECT_EQ(welch_t_test({2.0, 2.0}, {3.0, 3.0}).p, 0.0);  // t = -inf
  EXPECT_TRUE(std::isnan(mann_whitney_u({}, {1.0}).p));
  EXPECT_TRUE(std::isnan(cliffs_delta({1.0}, {})));
  EXPECT_DOUBLE_EQ(cliffs_delta({3, 4}, {1, 2}), 1.0);
  EXPECT_DOUBLE_EQ(cliffs_delta({1, 2}, {3, 4}), -1.0);
}

}  // namespace
}  // namespace gnp::compare

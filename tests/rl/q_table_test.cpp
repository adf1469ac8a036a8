#include "rl/q_table.hpp"

#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {
namespace {

using nlohmann::json;

std::string error_where(const json& j) {
  try {
    (void)q_table::parse(j, "node.q");
  } catch (const input_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(QTable, ShapeRowsAndMax) {
  q_table q(3, 4, 0.5);
  EXPECT_EQ(q.states(), 3U);
  EXPECT_EQ(q.actions(), 4U);
  EXPECT_EQ(q.size(), 12U);
  q(1, 2) = 2.0;
  q(1, 0) = -1.0;
  EXPECT_EQ(q.row(1)[2], 2.0);
  EXPECT_EQ(q.index(1, 2), 6U);
  EXPECT_EQ(q.values()[6], 2.0);
  EXPECT_EQ(q.max(1), 2.0);
  EXPECT_EQ(q.max(0), 0.5);
  EXPECT_THROW(q_table(0, 3), std::invalid_argument);
}

TEST(QTable, JsonRoundTripIsExact) {
  q_table q(2, 3);
  q(0, 0) = 0.1;
  q(0, 1) = -1.0 / 3.0;
  q(1, 2) = 1e-300;
  const json j = q;
  EXPECT_EQ(j["format"], "gnp.q_table");
  EXPECT_EQ(j["values"].size(), 2U);
  const q_table back = json::parse(j.dump()).get<q_table>();
  EXPECT_EQ(back, q);
}

TEST(QTable, BadJsonNamesTheField) {
  const json good = q_table(2, 2);
  EXPECT_EQ(error_where(good), "no error");

  json j = good;
  j.erase("states");
  EXPECT_EQ(error_where(j), "node.q.states: missing");
  j = good;
  j["actions"] = "two";
  EXPECT_EQ(error_where(j), "node.q.actions: must be an integer > 0, got \"two\"");
  j = good;
  j["format"] = "gnp.value_table";
  EXPECT_NE(error_where(j).find("node.q.format"), std::string::npos);
  j = good;
  j["version"] = 2;
  EXPECT_EQ(error_where(j), "node.q.version: must be 1, got 2");
  j = good;
  j["values"][1] = json::array({1.0});
  EXPECT_EQ(error_where(j), "node.q.values[1]: expected 2 entries, got 1");
  j = good;
  j["values"][0][1] = "x";
  EXPECT_EQ(error_where(j), "node.q.values[0][1]: must be a number, got \"x\"");
  j = good;
  j["values"].push_back(json::array({0, 0}));
  EXPECT_EQ(error_where(j), "node.q.values: expected 2 entries, got 3");
  EXPECT_EQ(error_where(json::array()), "node.q: must be an object");
  EXPECT_THROW(json::array().get<q_table>(), input_error);
  // Sizes the file claims but does not hold are refused before anything is allocated (10^12
  // values would be 8 TB).
  j = good;
  j["actions"] = 1'000'000'000'000LL;
  EXPECT_EQ(error_where(j), "node.q.values[0]: expected 1000000000000 entries, got 2");
}

TEST(ValueTable, JsonRoundTripAndValidation) {
  value_table v(3, 0.25);
  v[2] = 0.75;
  const json j = v;
  EXPECT_EQ(json::parse(j.dump()).get<value_table>(), v);
  json bad = j;
  bad["values"][1] = nullptr;
  try {
    (void)value_table::parse(bad, "v");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "v.values[1]");
  }
  bad = j;
  bad["states"] = 4;
  EXPECT_THROW((void)value_table::parse(bad), input_error);
}

}  // namespace
}  // namespace gnp::rl

#include "rl/epsilon_schedule.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {
namespace {

using nlohmann::json;

TEST(EpsilonSchedule, ConstantLinearExponential) {
  const auto c = epsilon_schedule::constant(0.2);
  EXPECT_EQ(c.value(0), 0.2);
  EXPECT_EQ(c.value(1000000), 0.2);

  const auto l = epsilon_schedule::linear(0.5, 0.1, 4);
  EXPECT_DOUBLE_EQ(l.value(0), 0.5);
  EXPECT_DOUBLE_EQ(l.value(1), 0.4);
  EXPECT_DOUBLE_EQ(l.value(2), 0.3);
  EXPECT_DOUBLE_EQ(l.value(4), 0.1);
  EXPECT_EQ(l.value(100), 0.1);

  const auto e = epsilon_schedule::exponential(1.0, 0.05, 0.5);
  EXPECT_DOUBLE_EQ(e.value(0), 1.0);
  EXPECT_DOUBLE_EQ(e.value(1), 0.5);
  EXPECT_DOUBLE_EQ(e.value(3), 0.125);
  EXPECT_EQ(e.value(5), 0.05);  // 1/32 is below the floor
  EXPECT_EQ(e.value(1000), 0.05);
}

TEST(EpsilonSchedule, DefaultIsTextbookConstant) {
  EXPECT_EQ(epsilon_schedule().value(123), 0.1);
  EXPECT_EQ(epsilon_schedule().kind(), schedule_kind::constant);
}

TEST(EpsilonSchedule, FactoriesRejectBadValues) {
  EXPECT_THROW(epsilon_schedule::constant(-0.1), std::invalid_argument);
  EXPECT_THROW(epsilon_schedule::linear(0.5, 0.1, 0), std::invalid_argument);
  EXPECT_THROW(epsilon_schedule::exponential(0.5, 0.1, 1.5), std::invalid_argument);
  EXPECT_THROW(epsilon_schedule::exponential(0.1, 0.5, 0.9), std::invalid_argument);
}

TEST(EpsilonSchedule, JsonRoundTrip) {
  for (const auto& s : {epsilon_schedule::constant(0.3), epsilon_schedule::linear(0.9, 0.0, 50),
                        epsilon_schedule::exponential(0.8, 0.01, 0.99)}) {
    const json j = s;
    EXPECT_EQ(json::parse(j.dump()).get<epsilon_schedule>(), s) << j.dump();
  }
}

TEST(EpsilonSchedule, BadJsonNamesTheField) {
  auto where = [](const json& j) {
    try {
      (void)epsilon_schedule::parse(j, "policy.schedule");
    } catch (const input_error& e) {
      return e.where();
    }
    return std::string("no error");
  };
  EXPECT_EQ(where(json{{"kind", "linear"}, {"start", 1}, {"steps", 10}}), "no error");
  EXPECT_EQ(where(json{{"kind", "cubic"}}), "policy.schedule.kind");
  EXPECT_EQ(where(json{{"kind", "linear"}}), "policy.schedule.steps");
  EXPECT_EQ(where(json{{"kind", "linear"}, {"steps", -1}}), "policy.schedule.steps");
  EXPECT_EQ(where(json{{"start", "high"}}), "policy.schedule.start");
  EXPECT_EQ(where(json{{"start", -1}}), "policy.schedule.start");
  EXPECT_EQ(where(json{{"kind", "exponential"}, {"rate", 0}}), "policy.schedule.rate");
  EXPECT_EQ(where(json{{"kind", "exponential"}, {"start", 0.1}, {"end", 0.2}}),
            "policy.schedule.end");
  EXPECT_EQ(where(json{{"strat", 0.1}}), "policy.schedule.strat");
  EXPECT_EQ(where(json(3)), "policy.schedule");
}

}  // namespace
}  // namespace gnp::rl

// The reward contract, on every registered id of both reward registries: the learning
// controllers' rewards (control/reward.hpp: deterministic, no state between steps, so one instance
// serves a whole training run) and GNP-RL's per-step rewards (fitness/reward_function.hpp: `begin`
// before every episode, `clone` per evaluation). Each builds from its defaults, gives finite
// rewards on random steps, gives the same reward for the same step, and refuses a parameter it
// does not have, naming it.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "control/reward.hpp"
#include "fitness/reward_function.hpp"
#include "tests/integration/conformance_support.hpp"

namespace gnp {
namespace {

using nlohmann::json;

struct step {
  sim::observation before, after;
  sim::command cmd;
};

std::vector<step> random_steps(std::uint64_t seed, std::size_t n) {
  rng r = rng::stream(seed, {tag("reward-conformance")});
  std::vector<step> steps;
  for (std::size_t i = 0; i < n; ++i) {
    step s;
    s.before = conformance::random_observation(r, i);
    s.cmd = conformance::random_command(r);
    s.after = conformance::random_observation(r, i + 1);
    steps.push_back(s);
  }
  return steps;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  return conformance::id_test_name(info.param);
}

struct ControlRewardConformance : ::testing::TestWithParam<std::string> {};

TEST_P(ControlRewardConformance, FiniteAndTheSameForTheSameStepWithNoStateBetweenSteps) {
  const auto a = control::reward_registry().create(GetParam(), "reward");
  const auto b = control::reward_registry().create(GetParam(), "reward");
  const auto steps = random_steps(3, 200);
  std::vector<double> first;
  for (const auto& s : steps) {
    first.push_back(a->reward(s.before, s.cmd, s.after));
    ASSERT_TRUE(std::isfinite(first.back())) << GetParam() << " step " << s.before.step;
  }
  // Another instance, and the same one again in reverse order: no state between steps.
  for (std::size_t i = steps.size(); i-- > 0;) {
    EXPECT_EQ(b->reward(steps[i].before, steps[i].cmd, steps[i].after), first[i]) << GetParam();
    EXPECT_EQ(a->reward(steps[i].before, steps[i].cmd, steps[i].after), first[i]) << GetParam();
  }
}

TEST_P(ControlRewardConformance, AParameterItDoesNotHaveIsRefusedByName) {
  conformance::refuses_an_unknown_parameter(control::reward_registry(), GetParam(), "reward");
}

INSTANTIATE_TEST_SUITE_P(Registered, ControlRewardConformance,
                         ::testing::ValuesIn(control::reward_registry().ids()), test_name);

struct StepRewardConformance : ::testing::TestWithParam<std::string> {};

TEST_P(StepRewardConformance, FiniteAndTheSameFromAClone) {
  const auto a = fitness::reward_registry().create(GetParam(), "reward");
  const auto steps = random_steps(4, 200);
  a->begin();
  std::vector<double> first;
  for (const auto& s : steps) {
    first.push_back(a->reward(s.before, s.cmd, s.after));
    ASSERT_TRUE(std::isfinite(first.back())) << GetParam() << " step " << s.before.step;
  }
  // A clone, and the original after `begin`, give the same episode again.
  const auto b = a->clone();
  for (auto* r : {a.get(), b.get()}) {
    r->begin();
    for (std::size_t i = 0; i < steps.size(); ++i)
      EXPECT_EQ(r->reward(steps[i].before, steps[i].cmd, steps[i].after), first[i])
          << GetParam() << " step " << i;
  }
}

TEST_P(StepRewardConformance, AParameterItDoesNotHaveIsRefusedByName) {
  conformance::refuses_an_unknown_parameter(fitness::reward_registry(), GetParam(), "reward");
}

INSTANTIATE_TEST_SUITE_P(Registered, StepRewardConformance,
                         ::testing::ValuesIn(fitness::reward_registry().ids()), test_name);

}  // namespace
}  // namespace gnp

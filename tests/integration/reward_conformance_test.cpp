// The reward contract, on every registered id of the one reward registry (control/reward.hpp),
// which serves the learning controllers' training, the controller node's on-line learning and
// GNP-RL: deterministic, no state between steps, so one instance serves a whole training run or
// every evaluation of a problem. Each builds from its defaults, gives finite rewards on random
// steps, gives the same reward for the same step, and refuses a parameter it does not have,
// naming it.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "control/reward.hpp"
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

struct RewardConformance : ::testing::TestWithParam<std::string> {};

TEST_P(RewardConformance, FiniteAndTheSameForTheSameStepWithNoStateBetweenSteps) {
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

TEST_P(RewardConformance, AParameterItDoesNotHaveIsRefusedByName) {
  conformance::refuses_an_unknown_parameter(control::reward_registry(), GetParam(), "reward");
}

INSTANTIATE_TEST_SUITE_P(Registered, RewardConformance,
                         ::testing::ValuesIn(control::reward_registry().ids()),
                         conformance::param_name);

TEST(RewardRegistry, IdsOfEarlierVersionsAndOtherSeparatorsAreRefusedWithTheIdMeant) {
  const auto message = [](const char* id) {
    try {
      (void)control::reward_registry().create(id, "problem.params.reward");
    } catch (const input_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("pursuit_reward"),
            "problem.params.reward.id: unknown reward 'pursuit_reward'; did you mean "
            "'pursuit-progress'? (its id in earlier versions)");
  EXPECT_EQ(message("wall_avoidance"),
            "problem.params.reward.id: unknown reward 'wall_avoidance'; did you mean "
            "'wall-avoidance'?");
  EXPECT_NE(message("walls").find("; known: pursuit, pursuit-avoid, pursuit-progress, "
                                  "wall-avoidance"),
            std::string::npos);
}

}  // namespace
}  // namespace gnp

#include "rl/learner_params.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {
namespace {

using nlohmann::json;

TEST(LearnerParams, ParseFillsDefaultsAndRoundTrips) {
  const auto p = learner_params::parse(
      json{{"alpha", 0.5},
           {"lambda", 0.9},
           {"traces", "replacing"},
           {"policy", {{"kind", "softmax"}, {"schedule", {{"start", 2.0}}}}}});
  EXPECT_EQ(p.alpha, 0.5);
  EXPECT_EQ(p.gamma, 0.9);
  EXPECT_EQ(p.lambda, 0.9);
  EXPECT_EQ(p.traces, trace_kind::replacing);
  EXPECT_EQ(p.policy.kind(), policy_kind::softmax);
  EXPECT_EQ(p.policy.parameter(), 2.0);
  const json j = p;
  EXPECT_EQ(json::parse(j.dump()).get<learner_params>(), p);
  EXPECT_EQ(learner_params::parse(nullptr), learner_params{});
}

TEST(LearnerParams, BadValuesNameTheField) {
  auto message = [](const json& j) {
    try {
      (void)learner_params::parse(j, "agent");
    } catch (const input_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(json{{"alpha", 0}}), "agent.alpha: must be in (0, 1], got 0.0");
  EXPECT_EQ(message(json{{"gamma", 1.5}}), "agent.gamma: must be in [0, 1], got 1.5");
  EXPECT_EQ(message(json{{"lambda", "high"}}), "agent.lambda: must be a number, got \"high\"");
  EXPECT_EQ(message(json{{"traces", "dutch"}}),
            "agent.traces: must be accumulating or replacing, got \"dutch\"");
  EXPECT_EQ(message(json{{"trace_cutoff", -1}}), "agent.trace_cutoff: must be >= 0, got -1.0");
  EXPECT_EQ(message(json{{"alhpa", 0.1}}), "agent.alhpa: unknown key");
  EXPECT_EQ(message(json{{"policy", {{"kind", "greedy"}}}}).substr(0, 18), "agent.policy.kind:");
  EXPECT_EQ(message(json::array()), "agent: must be an object, got []");
}

}  // namespace
}  // namespace gnp::rl

// The node function contract (evo/node_function.hpp), on every registered id: it builds from its
// defaults and binds its models; a judgment has ascending thresholds, at least two branches and
// a finite measure; a processing function leaves a finite command; a clone taken mid-episode
// and a fresh instance of the same spec do the same; and a parameter it does not have is refused
// by name.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "control/model_store.hpp"
#include "evo/node_function.hpp"
#include "tests/integration/conformance_support.hpp"

namespace gnp {
namespace {

using nlohmann::json;

struct NodeFunctionConformance : ::testing::TestWithParam<std::string> {
  control::model_store models;
  evo::node_function_ptr make(const json& spec) {
    evo::node_function_ptr f = evo::node_function_registry().create(spec, "node");
    f->bind_models(models);
    return f;
  }
  evo::node_function_ptr make() { return make(GetParam()); }
};

/// What the function does at `o`: the measure of a judgment, the command of a processing step
/// (from `in`, with param gene `param`).
struct outcome {
  double measure = 0.0;
  sim::command cmd;
  friend bool operator==(const outcome&, const outcome&) = default;
};

outcome apply(evo::node_function& f, const sim::observation& o, const sim::command& in,
              double param) {
  outcome out;
  if (f.type() == evo::node_type::judgment) {
    out.measure = f.measure(o);
  } else {
    out.cmd = in;
    f.process(o, param, out.cmd);
  }
  return out;
}

TEST_P(NodeFunctionConformance, ItsShapeIsConsistent) {
  const auto f = make();
  ASSERT_NE(f->type(), evo::node_type::start) << GetParam();
  const auto t = f->thresholds();
  if (f->type() == evo::node_type::judgment) {
    EXPECT_GE(f->branches(), 2) << GetParam();
    for (std::size_t i = 1; i < t.size(); ++i)
      EXPECT_LT(t[i - 1], t[i]) << GetParam() << " thresholds not ascending";
  } else {
    EXPECT_TRUE(t.empty()) << GetParam();
    EXPECT_EQ(f->branches(), 1) << GetParam();
  }
}

TEST_P(NodeFunctionConformance, FiniteOnRandomStepsAndTheSameFromACloneAndAFreshInstance) {
  const auto a = make();
  const auto fresh = make();
  rng r = rng::stream(5, {tag("node-conformance")});
  sim::episode_context ctx;
  ctx.seed = 4;
  a->reset(ctx);
  fresh->reset(ctx);
  evo::node_function_ptr b;
  for (std::uint64_t i = 0; i < 37; ++i) {
    const sim::observation o = conformance::random_observation(r, i);
    const sim::command in = conformance::random_command(r);
    const double param = r.uniform();
    if (i == 13) b = a->clone();
    const outcome got = apply(*a, o, in, param);
    if (a->type() == evo::node_type::judgment) {
      ASSERT_TRUE(std::isfinite(got.measure)) << GetParam() << " step " << i;
    } else {
      for (const double v :
           {got.cmd.left_mps, got.cmd.right_mps, got.cmd.speed_mps, got.cmd.steer_deg})
        ASSERT_TRUE(std::isfinite(v)) << GetParam() << " step " << i;
    }
    EXPECT_EQ(apply(*fresh, o, in, param), got) << GetParam() << " fresh instance, step " << i;
    if (b) {
      EXPECT_EQ(apply(*b, o, in, param), got) << GetParam() << " clone, step " << i;
    }
    const sim::observation next = conformance::random_observation(r, i + 1);
    for (auto* f : {a.get(), fresh.get(), b.get()})
      if (f != nullptr && f->learns()) f->learn(next, 0.5);
  }
}

TEST_P(NodeFunctionConformance, AParameterItDoesNotHaveIsRefusedByName) {
  conformance::refuses_an_unknown_parameter(evo::node_function_registry(), GetParam(), "node");
}

INSTANTIATE_TEST_SUITE_P(Registered, NodeFunctionConformance,
                         ::testing::ValuesIn(evo::node_function_registry().ids()),
                         conformance::param_name);

}  // namespace
}  // namespace gnp

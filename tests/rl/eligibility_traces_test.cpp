#include "rl/eligibility_traces.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp::rl {
namespace {

TEST(EligibilityTraces, AccumulatingAddsReplacingResets) {
  eligibility_traces acc(4, trace_kind::accumulating);
  eligibility_traces rep(4, trace_kind::replacing);
  for (auto* e : {&acc, &rep}) {
    e->visit(1);
    e->decay(0.5);
    e->visit(1);
  }
  EXPECT_EQ(acc[1], 1.5);
  EXPECT_EQ(rep[1], 1.0);
  acc.visit(2, 0.25);
  acc.visit(2, 0.25);
  EXPECT_EQ(acc[2], 0.5);
  EXPECT_EQ(acc.live(), 2U);
}

TEST(EligibilityTraces, ApplyUpdatesLiveEntriesThenDecays) {
  eligibility_traces e(3);
  std::vector<double> v(3, 0.0);
  e.visit(0);
  e.apply(v, 0.5, 0.25);  // v0 += 0.5 * 1
  e.visit(2);
  e.apply(v, 1.0, 0.25);  // v0 += 1 * 0.25, v2 += 1
  EXPECT_EQ(v[0], 0.75);
  EXPECT_EQ(v[1], 0.0);
  EXPECT_EQ(v[2], 1.0);
  EXPECT_EQ(e[0], 0.0625);
  EXPECT_EQ(e[2], 0.25);
  e.add_to(v, 4.0);
  EXPECT_EQ(v[0], 1.0);
  EXPECT_EQ(v[2], 2.0);
}

TEST(EligibilityTraces, CutoffDropsSmallTracesAndClearEmpties) {
  eligibility_traces e(2, trace_kind::accumulating, 0.1);
  e.visit(0);
  e.decay(0.5);
  EXPECT_EQ(e.live(), 1U);
  e.decay(0.1);  // 0.05 <= 0.1
  EXPECT_EQ(e.live(), 0U);
  EXPECT_EQ(e[0], 0.0);
  e.visit(1);
  e.visit(0);
  e.clear();
  EXPECT_EQ(e.live(), 0U);
  EXPECT_EQ(e[1], 0.0);
  // A zero decay kills every trace: lambda = 0 is the one-step method.
  std::vector<double> v(2, 0.0);
  e.visit(1);
  e.apply(v, 1.0, 0.0);
  EXPECT_EQ(e.live(), 0U);
  EXPECT_EQ(v[1], 1.0);
}

TEST(EligibilityTraces, KindNames) {
  EXPECT_EQ(parse_trace_kind("replacing", "x"), trace_kind::replacing);
  EXPECT_EQ(to_string(trace_kind::accumulating), "accumulating");
  EXPECT_THROW(parse_trace_kind("dutch", "x"), input_error);
  EXPECT_THROW(eligibility_traces(2, trace_kind::replacing, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace gnp::rl

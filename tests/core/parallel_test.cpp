#include "core/parallel.hpp"

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gnp {
namespace {

// One thread runs the slots in order on the caller's thread; more use the arena. Both must
// report the same failure, the lowest slot's.
class ParallelThreads : public ::testing::TestWithParam<int> {};

TEST_P(ParallelThreads, EverySlotRunsOnceAndTheLowestFailureIsReported) {
  parallel_executor ex(GetParam());
  std::vector<std::atomic<int>> runs(200);
  ex.for_each(runs.size(), [&](std::size_t i) { ++runs[i]; });
  for (const auto& r : runs)
    EXPECT_EQ(r.load(), 1);
  try {
    ex.for_each(100, [&](std::size_t i) {
      if (i == 37 || i == 80) throw std::runtime_error("slot " + std::to_string(i));
    });
    FAIL() << "no failure reported";
  } catch (const slot_failure& f) {
    EXPECT_EQ(f.slot(), 37u);
    EXPECT_STREQ(f.what(), "slot 37");
  }
}

INSTANTIATE_TEST_SUITE_P(Threads, ParallelThreads, ::testing::Values(1, 2));

}  // namespace
}  // namespace gnp

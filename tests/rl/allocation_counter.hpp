#pragma once
// Counts global operator new calls in this test binary, to check that per-step learner calls do
// not allocate (tests only; the replacement lives in tabular_learner_test.cpp).

#include <atomic>
#include <cstddef>

namespace gnp::rl::testing {

std::atomic<std::size_t>& allocations();

}  // namespace gnp::rl::testing

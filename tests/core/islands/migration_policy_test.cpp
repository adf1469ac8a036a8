#include "core/islands/migration_policy.hpp"

#include <cmath>
#include <limits>
#include <set>

#include <gtest/gtest.h>

namespace gnp {
namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();

TEST(MigrationPolicy, BestAndWorstFollowTheRanking) {
  const std::vector<double> f{3.0, 9.0, nan, 1.0, 9.0, 5.0};
  rng r(1);
  const auto best = emigrant_selection_registry().create("best", "s")(f, 3, r);
  EXPECT_EQ(best, (std::vector<std::size_t>{1, 4, 5}));  // ties keep population order
  const auto worst = replacement_registry().create("worst", "r")(f, 2, r);
  EXPECT_EQ(worst, (std::vector<std::size_t>{2, 3}));  // NaN is the worst
}

TEST(MigrationPolicy, RandomIsDistinctAndSeeded) {
  const std::vector<double> f(10, 1.0);
  for (const char* id : {"random"}) {
    for (auto* reg : {&emigrant_selection_registry(), &replacement_registry()}) {
      const auto p = reg->create(id, "p");
      rng a(42), b(42);
      const auto x = p(f, 6, a);
      EXPECT_EQ(x, p(f, 6, b));
      EXPECT_EQ(std::set<std::size_t>(x.begin(), x.end()).size(), 6U);
      for (const auto i : x)
        EXPECT_LT(i, 10U);
    }
  }
  // Every index gets chosen over many draws (not stuck on a prefix).
  std::set<std::size_t> seen;
  const auto p = replacement_registry().create("random", "p");
  for (std::uint64_t k = 0; k < 50; ++k) {
    rng r(k);
    for (const auto i : p(f, 2, r))
      seen.insert(i);
  }
  EXPECT_EQ(seen.size(), 10U);
}

TEST(MigrationPolicy, UnknownIdListsTheKnownOnes) {
  try {
    emigrant_selection_registry().resolve("elite", "islands.selection");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "islands.selection.id: unknown island emigrant selection 'elite'; known: best, "
              "random");
  }
}

}  // namespace
}  // namespace gnp

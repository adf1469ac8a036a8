#include "core/islands/island_config.hpp"

#include <set>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp {
namespace {

std::string islands_error_of(const nlohmann::json& given, std::size_t population = 20,
                             long long keep_last = 3) {
  try {
    resolve_islands(given, population, keep_last);
  } catch (const input_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(IslandConfig, DefaultsAreFilledAndPoliciesResolved) {
  const auto r = resolve_islands(nlohmann::json::object(), 20, 3);
  EXPECT_EQ(r.at("count"), 4);
  EXPECT_EQ(r.at("migration_interval"), 10);
  EXPECT_EQ(r.at("migrants"), 2);
  EXPECT_EQ(r.at("topology"), "ring");
  EXPECT_EQ(r.at("selection"),
            (nlohmann::json{{"id", "best"}, {"params", nlohmann::json::object()}}));
  EXPECT_EQ(r.at("replacement").at("id"), "worst");
  const auto c = island_config::from_json(r);
  EXPECT_EQ(c.count, 4U);
  EXPECT_FALSE(c.migrates_after(8));
  EXPECT_TRUE(c.migrates_after(9));
  EXPECT_TRUE(c.migrates_after(19));
}

TEST(IslandConfig, BadValuesNameTheField) {
  EXPECT_EQ(islands_error_of({{"count", 0}}), "islands.count: must be >= 1, got 0");
  EXPECT_NE(islands_error_of({{"topology", "star"}}).find("islands.topology"), std::string::npos);
  EXPECT_NE(islands_error_of({{"selection", "fittest"}}).find("islands.selection.id"),
            std::string::npos);
  EXPECT_NE(islands_error_of({{"replacemnt", "worst"}}).find("islands.replacemnt"),
            std::string::npos);
  EXPECT_NE(islands_error_of({{"migration_interval", 0}}).find("islands.migration_interval"),
            std::string::npos);
  // 3 sources of 7 migrants fill 21 of 20 slots.
  EXPECT_NE(islands_error_of({{"count", 4}, {"migrants", 7}, {"topology", "fully_connected"}})
                .find("islands.migrants"),
            std::string::npos);
  EXPECT_EQ(islands_error_of({{"count", 4}, {"migrants", 6}, {"topology", "fully_connected"}}),
            "no error");
  EXPECT_NE(islands_error_of({}, 20, 2).find("checkpoint.keep_last"), std::string::npos);
  EXPECT_NE(islands_error_of(7).find("islands: must be an object"), std::string::npos);
}

TEST(IslandConfig, SeedsDifferPerIsland) {
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < 16; ++i)
    seeds.insert(island_seed(1, i));
  EXPECT_EQ(seeds.size(), 16U);
  EXPECT_NE(island_seed(1, 0), island_seed(2, 0));
  EXPECT_EQ(island_of_id(island_first_id(5) + 123), 5U);
}

TEST(IslandConfig, TopologiesNameOtherIslands) {
  island_config c;
  c.count = 5;
  c.topology = island_topology::ring;
  EXPECT_EQ(migration_sources(c, 0, 1, 9), (std::vector<std::size_t>{4}));
  EXPECT_EQ(migration_sources(c, 3, 1, 9), (std::vector<std::size_t>{2}));
  c.topology = island_topology::fully_connected;
  EXPECT_EQ(migration_sources(c, 1, 1, 9), (std::vector<std::size_t>{0, 4, 3, 2}));
  c.topology = island_topology::random;
  std::set<std::size_t> seen;
  for (std::uint64_t g = 0; g < 200; ++g) {
    const auto s = migration_sources(c, 2, 7, g);
    ASSERT_EQ(s.size(), 1U);
    EXPECT_NE(s[0], 2U);
    EXPECT_LT(s[0], 5U);
    EXPECT_EQ(s, migration_sources(c, 2, 7, g));  // a function of (seed, generation, island)
    seen.insert(s[0]);
  }
  EXPECT_EQ(seen.size(), 4U);
  c.count = 1;
  EXPECT_TRUE(migration_sources(c, 0, 1, 9).empty());
}

}  // namespace
}  // namespace gnp

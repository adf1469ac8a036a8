#include "core/islands/in_process_link.hpp"

#include <thread>

#include <gtest/gtest.h>

namespace gnp {
namespace {

TEST(IslandLinkParallel, AllGatherHandsEveryIslandEveryContributionInOrder) {
  const std::size_t k = 4;
  in_process_hub hub(k, std::chrono::seconds(30));
  std::vector<std::vector<std::vector<std::string>>> seen(k);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < k; ++i)
    threads.emplace_back([&, i] {
      in_process_link link(hub, i);
      for (int round = 0; round < 50; ++round)
        seen[i].push_back(link.all_gather(std::to_string(round) + ":" + std::to_string(i)));
    });
  for (auto& t : threads)
    t.join();
  for (std::size_t i = 0; i < k; ++i) {
    ASSERT_EQ(seen[i].size(), 50U);
    for (int round = 0; round < 50; ++round)
      for (std::size_t j = 0; j < k; ++j)
        EXPECT_EQ(seen[i][round][j], std::to_string(round) + ":" + std::to_string(j));
  }
}

TEST(IslandLinkParallel, AbortWakesTheWaitingIslands) {
  in_process_hub hub(3, std::chrono::seconds(30));
  std::vector<std::string> errors(2);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < 2; ++i)
    threads.emplace_back([&, i] {
      try {
        in_process_link(hub, i).all_gather("x");
      } catch (const island_failure& e) {
        errors[i] = e.what();
      }
    });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  hub.abort("island 2 failed: boom");
  for (auto& t : threads)
    t.join();
  EXPECT_EQ(errors[0], "island 2 failed: boom");
  EXPECT_EQ(errors[1], "island 2 failed: boom");
  EXPECT_THROW(in_process_link(hub, 2).all_gather("late"), island_failure);
}

TEST(IslandLinkParallel, AMissingIslandTimesOut) {
  in_process_hub hub(2, std::chrono::milliseconds(100));
  const auto t0 = std::chrono::steady_clock::now();
  try {
    in_process_link(hub, 0).all_gather("alone");
    FAIL();
  } catch (const island_failure& e) {
    EXPECT_NE(std::string(e.what()).find("did not arrive"), std::string::npos);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

}  // namespace
}  // namespace gnp

#include "sim/controllers/random.hpp"

#include <gtest/gtest.h>

namespace gnp::sim {
namespace {

TEST(RandomController, SeededHeldAndInRange) {
  random_controller c(3, 0.7);
  episode_context ctx;
  ctx.seed = 5;
  ctx.episode_index = 2;
  c.reset(ctx);
  const observation o;
  std::vector<command> cmds;
  for (int i = 0; i < 30; ++i)
    cmds.push_back(c.act(o));
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    EXPECT_EQ(cmds[i].mode, command_mode::wheels);
    EXPECT_LE(std::abs(cmds[i].left_mps), 0.7);
    EXPECT_LE(std::abs(cmds[i].right_mps), 0.7);
    if (i % 3 != 0) {
      EXPECT_EQ(cmds[i], cmds[i - 1]);
    }
  }
  EXPECT_NE(cmds[0], cmds[3]);
  // Another episode draws other commands.
  ctx.episode_index = 3;
  c.reset(ctx);
  EXPECT_NE(c.act(o), cmds[0]);
}

}  // namespace
}  // namespace gnp::sim

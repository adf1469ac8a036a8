#include "sim/controller.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp::sim {
namespace {

// Every registered controller follows the contract: builds from its defaults, clones into an
// independent copy that gives the same commands, and is deterministic after reset.
TEST(Controller, ConformanceOfEveryRegisteredController) {
  for (const auto& id : controller_registry().ids()) {
    const controller_ptr a = controller_registry().create(id, "controller");
    episode_context ctx;
    ctx.seed = 3;
    ctx.episode_index = 1;
    a->reset(ctx);
    const controller_ptr b = a->clone();
    observation o;
    for (int i = 0; i < 50; ++i) {
      o.step = static_cast<std::uint64_t>(i);
      o.ball_angle_deg = -170.0 + 7.0 * i;
      o.ball_distance_m = 0.5;
      EXPECT_EQ(a->act(o), b->act(o)) << id << " step " << i;
    }
    // reset restarts the same sequence.
    a->reset(ctx);
    const controller_ptr c = controller_registry().create(id, "controller");
    c->reset(ctx);
    for (int i = 0; i < 20; ++i)
      EXPECT_EQ(a->act(o), c->act(o)) << id;
    EXPECT_NO_THROW(a->from_json(a->to_json())) << id;
  }
}

TEST(Controller, NoLearnedStateByDefault) {
  const controller_ptr idle = controller_registry().create("idle", "controller");
  EXPECT_TRUE(idle->to_json().is_null());
  EXPECT_FALSE(idle->learns());
  EXPECT_THROW(idle->from_json({{"q", 1}}), input_error);
}

TEST(Controller, UnknownIdsAndBadParams) {
  try {
    controller_registry().create("chase", "controller");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("known: "), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("pursue"), std::string::npos);
  }
  try {
    controller_registry().create({{"id", "random"}, {"params", {{"hold_steps", 0}}}}, "controller");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "controller.params.hold_steps");
  }
}

}  // namespace
}  // namespace gnp::sim

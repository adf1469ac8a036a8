#include "sim/controller.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp::sim {
namespace {

// The contract on every registered controller, with all of them linked in:
// tests/integration/controller_conformance_test.cpp.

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

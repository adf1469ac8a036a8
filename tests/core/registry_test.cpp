#include "core/registry.hpp"

#include <gtest/gtest.h>

namespace gnp {
namespace {

using int_registry = registry<int, int>;

int_registry& make_test_registry() {
  static int_registry r("test-product");
  static const bool once = [] {
    r.add({"scale", "multiplies", schema().integer("k", 2, 1, 10, "factor"),
           [](const nlohmann::json& p, int x) { return static_cast<int>(p.at("k")) * x; }});
    r.add({"fail", "rejects a relation", schema(),
           [](const nlohmann::json&, int) -> int { throw input_error("k", "does not fit"); }});
    return true;
  }();
  (void)once;
  return r;
}

TEST(Registry, CreatesFromIdOrSpec) {
  auto& r = make_test_registry();
  EXPECT_EQ(r.create("scale", "f", 5), 10);
  EXPECT_EQ(r.create({{"id", "scale"}, {"params", {{"k", 3}}}}, "f", 5), 15);
}

TEST(Registry, UnknownIdListsKnownOnes) {
  try {
    make_test_registry().create("nope", "fitness", 1);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "fitness.id: unknown test-product 'nope'; known: fail, scale");
  }
}

TEST(Registry, ParamErrorsCarryThePath) {
  try {
    make_test_registry().create({{"id", "scale"}, {"params", {{"k", 0}}}}, "fitness", 1);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "fitness.params.k: must be >= 1, got 0");
  }
  try {
    make_test_registry().create("fail", "fitness", 1);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "fitness.params.k: does not fit");
  }
  try {
    make_test_registry().create({{"id", "scale"}, {"param", {}}}, "fitness", 1);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "fitness.param: unknown key; known keys: id, params");
  }
}

TEST(Registry, DuplicateIsALogicError) {
  EXPECT_THROW(make_test_registry().add({"scale", "", schema(), nullptr}), std::logic_error);
}

TEST(Registry, CatalogSeesIt) {
  make_test_registry();
  bool found = false;
  for (const auto* r : registry_catalog())
    found |= r->kind() == "test-product";
  EXPECT_TRUE(found);
  EXPECT_EQ(make_test_registry().describe().size(), 2U);
}

}  // namespace
}  // namespace gnp

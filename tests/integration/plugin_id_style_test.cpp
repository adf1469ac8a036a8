// Every registered plug-in id, of every registry and genome kind, is kebab case, and the same id
// written with '_' (its form in earlier versions for many of them) is refused with a message
// naming the registered one.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/experiment.hpp"
#include "core/registry.hpp"

namespace gnp {
namespace {

std::string snake(std::string id) {
  for (char& c : id)
    if (c == '-') c = '_';
  return id;
}

TEST(PluginIdStyle, EveryRegisteredIdIsKebabCase) {
  std::size_t ids = 0;
  for (const registry_base* r : registry_catalog())
    for (const std::string& id : r->ids()) {
      EXPECT_TRUE(is_plugin_id(id)) << r->kind() << " '" << id << "'";
      ++ids;
    }
  for (const auto& [id, kind] : experiment_kinds())
    EXPECT_TRUE(is_plugin_id(id)) << "genome kind '" << id << "'";
  // The soccer plug-ins are linked into this binary: far more than a handful of ids.
  EXPECT_GT(ids, 80U);
}

TEST(PluginIdStyle, TheSnakeCaseFormOfAnIdGetsADidYouMean) {
  std::size_t checked = 0;
  for (const registry_base* r : registry_catalog())
    for (const std::string& id : r->ids()) {
      if (id.find('-') == std::string::npos) continue;
      SCOPED_TRACE(r->kind() + " '" + id + "'");
      EXPECT_NO_THROW(r->require(id, "x.id"));
      try {
        r->require(snake(id), "x.id");
        ADD_FAILURE() << "accepted";
      } catch (const input_error& e) {
        EXPECT_EQ(std::string(e.what()), "x.id: unknown " + r->kind() + " '" + snake(id) +
                                             "'; did you mean '" + id + "'?");
      }
      ++checked;
    }
  EXPECT_GT(checked, 40U);
  try {
    (void)resolve_config({{"genome", {{"id", "real_vector"}}}});
    ADD_FAILURE() << "accepted";
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "genome.id: unknown genome kind 'real_vector'; did you mean 'real-vector'?");
  }
}

TEST(PluginIdStyle, AnIdOfAnotherStyleCannotRegister) {
  for (const char* good : {"fuzzy-rl", "close-to-wall-1", "gnp", "x2"})
    EXPECT_TRUE(is_plugin_id(good)) << good;
  for (const char* bad : {"", "hill_climb", "Fuzzy-rl", "-gnp", "gnp-", "a--b", "a b", "a.b"})
    EXPECT_FALSE(is_plugin_id(bad)) << bad;
  // Registries live for the process (the catalog keeps a pointer), so this one is static too.
  static registry<int> r("style-test product");
  EXPECT_THROW(r.add({"snake_case", "", schema(), nullptr}), std::logic_error);
  if (r.find("kebab-case") == nullptr) {
    EXPECT_NO_THROW(r.add({"kebab-case", "", schema(), nullptr}));
  }
}

}  // namespace
}  // namespace gnp

#include "core/checkpoint.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace gnp {
namespace {

std::filesystem::path fresh(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("gnp_ckpt_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

nlohmann::json doc(int generation) {
  return {{"format", checkpoint_format_name},
          {"version", checkpoint_format_version},
          {"config_sha256", "abc"},
          {"generation", generation}};
}

TEST(Checkpoint, FileNamesSortByGeneration) {
  EXPECT_EQ(checkpoint_file_name(42, "json"), "gen-000042.json");
  const auto d = fresh("names");
  for (int g : {3, 12, 1})
    write_checkpoint_document(d, g, doc(g), {100, 0, "json"});
  std::ofstream(d / "notes.txt") << "x";
  const auto all = list_checkpoints(d);
  ASSERT_EQ(all.size(), 3U);
  EXPECT_EQ(all[0].first, 1U);
  EXPECT_EQ(all[2].first, 12U);
}

TEST(Checkpoint, TruncatedFileIsCorrupt) {
  const auto d = fresh("truncated");
  write_checkpoint_document(d, 0, doc(0), {3, 0, "json"});
  const auto file = d / "gen-000000.json";
  const auto size = std::filesystem::file_size(file);
  std::filesystem::resize_file(file, size / 2);
  EXPECT_THROW(read_checkpoint_document(file, "abc"), corrupt_checkpoint);
}

TEST(Checkpoint, WrongVersionAndHashAreRefusedNamingTheField) {
  const auto d = fresh("version");
  auto bad = doc(0);
  bad["version"] = 999;
  write_checkpoint_document(d, 0, bad, {3, 0, "json"});
  try {
    read_checkpoint_document(d / "gen-000000.json", "abc");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("gen-000000.json: version"), std::string::npos);
  }
  write_checkpoint_document(d, 1, doc(1), {3, 0, "json"});
  try {
    read_checkpoint_document(d / "gen-000001.json", "def");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("gen-000001.json: config_sha256"), std::string::npos);
  }
}

}  // namespace
}  // namespace gnp

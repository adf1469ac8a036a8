#include "core/json_io.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("gnp_json_io_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(JsonIo, AtomicWriteReplacesAndLeavesNoTemporary) {
  const auto d = temp_dir("atomic");
  write_file_atomic(d / "a.json", "{\"x\": 1}\n");
  write_file_atomic(d / "a.json", "{\"x\": 2}\n");
  EXPECT_EQ(read_json_file(d / "a.json").at("x"), 2);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(d)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(JsonIo, BatchWriteMakesEveryFileWholeAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "gnp_json_io_batch";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "b.txt", "old");
  const std::string a = "first", b(100000, 'b'), c = "third";
  write_files_atomic(dir, {{"a.txt", &a}, {"b.txt", &b}, {"c.txt", &c}});
  EXPECT_EQ(read_text_file(dir / "a.txt"), a);
  EXPECT_EQ(read_text_file(dir / "b.txt"), b);
  EXPECT_EQ(read_text_file(dir / "c.txt"), c);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_FALSE(is_atomic_write_temporary(e.path().filename().string())) << e.path();
    ++files;
  }
  EXPECT_EQ(files, 3u);
  // A failing batch (a name that is a folder cannot be replaced by a file) leaves no temporary.
  std::filesystem::create_directories(dir / "d.txt" / "x");
  EXPECT_THROW(write_files_atomic(dir, {{"e.txt", &a}, {"d.txt", &b}}), std::runtime_error);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_FALSE(is_atomic_write_temporary(e.path().filename().string())) << e.path();
}

TEST(JsonIo, CommentsAreAllowedInConfigs) {
  const auto d = temp_dir("comments");
  std::ofstream(d / "c.json") << "// a comment\n{\"a\": /* inline */ 3}\n";
  EXPECT_EQ(read_json_file(d / "c.json").at("a"), 3);
}

TEST(JsonIo, ErrorsNameTheFile) {
  const auto d = temp_dir("errors");
  std::ofstream(d / "bad.json") << "{\"a\": ";
  try {
    read_json_file(d / "bad.json");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: not valid JSON"), std::string::npos);
  }
  EXPECT_THROW(read_json_file(d / "missing.json"), input_error);
}

TEST(JsonIo, FormatDoubleRoundTrips) {
  for (const double x : {0.1, 1.0 / 3.0, -2.5e-300, 123456789.125, 0.0}) {
    EXPECT_EQ(std::stod(format_double(x)), x);
  }
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(std::numeric_limits<double>::quiet_NaN()), "nan");
}

}  // namespace
}  // namespace gnp

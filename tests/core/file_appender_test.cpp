#include "core/file_appender.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/json_io.hpp"

namespace gnp {
namespace {

std::filesystem::path appender_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("gnp_appender_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(FileAppender, RowsReachTheFileAtFlushAfterWhatItHeld) {
  const auto d = appender_dir("flush");
  write_file_atomic(d / "rows.csv", "header\n");
  file_appender out(d / "rows.csv");
  out.append("1\n");
  out.buffer() += "2\n";
  out.appended();
  // Buffered: a generation costs no system call.
  EXPECT_EQ(read_text_file(d / "rows.csv"), "header\n");
  out.flush();
  EXPECT_EQ(read_text_file(d / "rows.csv"), "header\n1\n2\n");
  out.append("3\n");
  out.close();
  EXPECT_EQ(read_text_file(d / "rows.csv"), "header\n1\n2\n3\n");
  EXPECT_FALSE(out.is_open());
}

TEST(FileAppender, AFullBufferFlushesOnItsOwnAndTheDestructorFlushesTheRest) {
  const auto d = appender_dir("full");
  {
    file_appender out(d / "rows.csv");
    const std::string row(1000, 'x');
    std::size_t written = 0;
    while (written < file_appender::max_buffered) {
      out.append(row);
      written += row.size();
    }
    EXPECT_GE(std::filesystem::file_size(d / "rows.csv"), file_appender::max_buffered);
    out.append("tail");
  }
  const std::string all = read_text_file(d / "rows.csv");
  EXPECT_EQ(all.size() % 1000, 4u);
  EXPECT_TRUE(all.ends_with("xtail"));
}

TEST(FileAppender, AFileThatCannotBeOpenedIsNamed) {
  const auto d = appender_dir("missing");
  try {
    file_appender out(d / "no" / "such" / "rows.csv");
    FAIL() << "opened a file in a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rows.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gnp

#include "core/run_lock.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp {
namespace {

std::filesystem::path lock_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("gnp_lock_" + name);
  std::filesystem::remove_all(d);
  return d;
}

TEST(RunLock, ASecondHolderIsRefusedNamingTheFirstUntilItLetsGo) {
  const auto dir = lock_dir("second");
  std::optional<run_lock> first;
  first.emplace(dir, "gnp resume runs/a");
  EXPECT_TRUE(std::filesystem::exists(dir / "lock"));
  try {
    run_lock second(dir, "gnp run --out runs/a");
    FAIL() << "a second lock was granted";
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), dir.string());
    EXPECT_EQ(e.detail().rfind("is in use by process " + std::to_string(::getpid()) +
                                   " (gnp resume runs/a); wait for it to end",
                               0),
              0u)
        << e.what();
  }
  first.reset();
  EXPECT_NO_THROW(run_lock third(dir, "gnp resume runs/a"));
}

TEST(RunLock, MakesTheDirectoryAndRefusesOneItCannotMake) {
  const auto dir = lock_dir("made") / "deeper";
  { const run_lock lock(dir, "x"); }
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  const auto file = lock_dir("file");
  std::filesystem::create_directories(file.parent_path());
  { std::ofstream(file.string()) << "not a directory"; }
  EXPECT_THROW(run_lock(file / "run", "x"), input_error);
}

}  // namespace
}  // namespace gnp

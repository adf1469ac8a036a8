#pragma once
// Test helpers: the Debian `fuzzylite` command as a reference oracle, FLD files and input grids.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "fuzzy/number_text.hpp"
#include "fuzzy/system.hpp"

namespace gnp::fuzzy::test {

inline std::filesystem::path data_dir() {
  return std::filesystem::path(GNP_SOURCE_DIR) / "tests" / "data" / "fuzzy";
}

/// Every FLL system of the oracle suite, sorted by name.
inline std::vector<std::filesystem::path> oracle_systems() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(data_dir()))
    if (e.path().extension() == ".fll") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// A fresh directory for one test's files.
inline std::filesystem::path temp_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = tag + "_" + (info ? std::string(info->name()) : "x");
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  const auto dir = std::filesystem::path(::testing::TempDir()) /
                   ("gnp_fuzzy_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

struct fld {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

inline fld read_fld(const std::filesystem::path& path) {
  std::ifstream in(path);
  fld out;
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;)
      tokens.push_back(w);
    if (tokens.empty()) continue;
    if (first) {
      first = false;
      if (!parse_number(tokens[0])) {
        out.header = tokens;
        continue;
      }
    }
    std::vector<double> row;
    for (const auto& t : tokens) {
      const auto x = parse_number(t);
      row.push_back(x ? *x : std::numeric_limits<double>::quiet_NaN());
    }
    out.rows.push_back(std::move(row));
  }
  return out;
}

/// Fails the current test (not a skip) when the oracle binary is missing.
inline bool fuzzylite_available() {
  const bool ok = std::system("command -v fuzzylite > /dev/null 2>&1") == 0;
  if (!ok) ADD_FAILURE() << "the fuzzylite command is missing: install it (scripts/deps.sh test)";
  return ok;
}

/// Values per input for a grid of at most about `max_rows` rows.
inline int grid_values(std::size_t inputs, double max_rows = 2500.0) {
  const int n = static_cast<int>(std::floor(std::pow(max_rows, 1.0 / static_cast<double>(inputs))));
  return std::clamp(n, 2, 501);
}

/// fuzzylite's `-values N -scope EachVariable` grid: value i = min + i * range / (N - 1), the last
/// input varying fastest.
inline std::vector<std::vector<double>> grid(const fuzzy::system& s, int n) {
  std::vector<std::vector<double>> rows;
  const std::size_t k = s.inputs.size();
  std::vector<int> index(k, 0);
  const int resolution = n - 1;
  while (true) {
    std::vector<double> row(k);
    for (std::size_t i = 0; i < k; ++i) {
      const auto& v = s.inputs[i];
      row[i] = v.minimum + index[i] * (v.maximum - v.minimum) / std::max(1, resolution);
    }
    rows.push_back(row);
    std::size_t i = k;
    while (i > 0) {
      --i;
      if (++index[i] <= resolution) break;
      index[i] = 0;
      if (i == 0) return rows;
    }
    if (k == 0) return rows;
  }
}

/// Seeded inputs spreading 20% beyond each range (exercises lock-range and empty outputs).
inline std::vector<std::vector<double>> random_inputs(const fuzzy::system& s, std::size_t count,
                                                      std::uint64_t seed) {
  gnp::rng r(seed);
  std::vector<std::vector<double>> rows(count, std::vector<double>(s.inputs.size()));
  for (auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) {
      const auto& v = s.inputs[i];
      const double margin = 0.2 * (v.maximum - v.minimum);
      row[i] = r.uniform(v.minimum - margin, v.maximum + margin);
    }
  return rows;
}

inline int run(const std::string& command) {
  return std::system(command.c_str());
}

/// fuzzylite's outputs on its own grid.
inline fld fuzzylite_grid(const std::filesystem::path& fll, int n,
                          const std::filesystem::path& dir) {
  const auto out = dir / (fll.stem().string() + ".grid.fld");
  const std::string cmd = "fuzzylite -i '" + fll.string() + "' -of fld -values " +
                          std::to_string(n) + " -scope EachVariable -decimals 9 -o '" +
                          out.string() + "' < /dev/null > '" + (dir / "fuzzylite.log").string() +
                          "' 2>&1";
  EXPECT_EQ(run(cmd), 0) << cmd;
  return read_fld(out);
}

/// fuzzylite's outputs on given input rows (written exactly, read back exactly).
inline fld fuzzylite_rows(const std::filesystem::path& fll,
                          const std::vector<std::vector<double>>& rows,
                          const std::filesystem::path& dir) {
  const auto in = dir / (fll.stem().string() + ".inputs.fld");
  {
    std::ofstream o(in);
    for (const auto& row : rows) {
      for (std::size_t i = 0; i < row.size(); ++i)
        o << (i ? " " : "") << format_number(row[i]);
      o << "\n";
    }
  }
  const auto out = dir / (fll.stem().string() + ".rows.fld");
  const std::string cmd = "fuzzylite -i '" + fll.string() + "' -of fld -d '" + in.string() +
                          "' -decimals 12 -o '" + out.string() + "' < /dev/null > '" +
                          (dir / "fuzzylite.log").string() + "' 2>&1";
  EXPECT_EQ(run(cmd), 0) << cmd;
  return read_fld(out);
}

/// |ours - reference| <= 1e-6 x (output range), NaN where the reference is NaN.
inline ::testing::AssertionResult close(double ours, double reference, double range) {
  if (std::isnan(reference)) {
    if (std::isnan(ours)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "expected nan, got " << format_number(ours);
  }
  const double tolerance = 1e-6 * std::max(range, 1e-300);
  if (std::abs(ours - reference) <= tolerance || ours == reference)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "expected " << format_number(reference) << ", got " << format_number(ours)
         << " (tolerance " << format_number(tolerance) << ")";
}

}  // namespace gnp::fuzzy::test

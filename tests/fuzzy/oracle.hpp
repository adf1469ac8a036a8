#pragma once
// Test helpers: the Debian `fuzzylite` command as a reference oracle, FLD files and input grids.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "fuzzy/fll.hpp"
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

/// The example systems of the installed fuzzylite package (`dpkg -L fuzzylite`), sorted; empty
/// when the package is not installed.
inline std::vector<std::filesystem::path> fuzzylite_examples() {
  const std::filesystem::path root = "/usr/share/doc/fuzzylite/examples";
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(root, ec)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root, ec))
    if (e.path().extension() == ".fll") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// Systems fuzzylite refuses to read (bad Function formulas); gnp must refuse them too.
inline std::vector<std::filesystem::path> refused_systems() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(data_dir() / "refused"))
    if (e.path().extension() == ".fll") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// fuzzylite's outputs on its `-values n` grid, or nothing when it refuses the system: its
/// command then prints the error and exits with 0, writing no rows. `why` receives the error.
inline std::optional<fld> fuzzylite_grid_or_refusal(const std::filesystem::path& fll, int n,
                                                    const std::filesystem::path& dir,
                                                    std::string& why) {
  const auto out = dir / "suite.grid.fld";
  const auto log = dir / "suite.log";
  std::filesystem::remove(out);
  const std::string cmd = "fuzzylite -i '" + fll.string() + "' -of fld -values " +
                          std::to_string(n) + " -scope EachVariable -decimals 9 -o '" +
                          out.string() + "' < /dev/null > '" + log.string() + "' 2>&1";
  EXPECT_EQ(run(cmd), 0) << cmd;
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fld ref = read_fld(out);
  if (text.find("error]") != std::string::npos || ref.rows.empty()) {
    why = text.substr(0, text.find('\n'));
    return std::nullopt;
  }
  return ref;
}

/// Evaluates rows in order (no restart, as fuzzylite's command) and returns the output rows.
using evaluator = std::function<std::vector<std::vector<double>>(
    const fuzzy::system&, const std::vector<std::vector<double>>&)>;

/// Every system either matches fuzzylite on a grid of about `rows` points (within `close`) or
/// is refused by fuzzylite and by gnp (an `input_error` when read). Returns one line per system
/// with its outcome, and a last line with the counts; adds a failure for every other case.
inline std::vector<std::string> check_suite(const std::vector<std::filesystem::path>& systems,
                                            const std::filesystem::path& root,
                                            const evaluator& evaluate,
                                            const std::filesystem::path& dir, double rows = 300) {
  std::vector<std::string> table;
  int matches = 0, refused = 0, other = 0;
  for (const auto& path : systems) {
    const std::string name = std::filesystem::relative(path, root).string();
    std::optional<fuzzy::system> sys;
    std::string ours;
    try {
      sys = read_fll_file(path.string());
    } catch (const input_error& e) {
      ours = e.what();
    }
    const int n = sys ? grid_values(sys->inputs.size(), rows) : 3;
    std::string theirs;
    const std::optional<fld> ref = fuzzylite_grid_or_refusal(path, n, dir, theirs);
    if (!sys || !ref) {
      if (!sys && !ref) {
        ++refused;
        table.push_back(name + ": refused by both (gnp: " + ours + "; fuzzylite: " + theirs + ")");
      } else {
        ++other;
        table.push_back(name + ": OTHER, refused by " + (sys ? "fuzzylite only" : "gnp only"));
        ADD_FAILURE() << name << ": gnp " << (sys ? "reads it" : "refuses it: " + ours)
                      << ", fuzzylite " << (ref ? "reads it" : "refuses it: " + theirs);
      }
      continue;
    }
    const auto input_rows = grid(*sys, n);
    const std::size_t k = sys->inputs.size();
    const auto outputs = evaluate(*sys, input_rows);
    int failures = 0;
    if (ref->rows.size() != input_rows.size()) {
      ++failures;
      ADD_FAILURE() << name << ": fuzzylite gave " << ref->rows.size() << " rows, expected "
                    << input_rows.size();
    }
    for (std::size_t r = 0; r < input_rows.size() && r < ref->rows.size() && failures < 5; ++r)
      for (std::size_t o = 0; o < sys->outputs.size(); ++o) {
        const auto& v = sys->outputs[o];
        const auto ok = close(outputs[r][o], ref->rows[r][k + o], v.maximum - v.minimum);
        if (!ok && ++failures <= 5)
          ADD_FAILURE() << name << " row " << r << " output " << v.name << ": " << ok.message();
      }
    if (failures == 0) {
      ++matches;
      table.push_back(name + ": matches (" + std::to_string(input_rows.size()) + " rows)");
    } else {
      ++other;
      table.push_back(name + ": OTHER, differs from fuzzylite");
    }
  }
  table.push_back(std::to_string(systems.size()) + " systems: " + std::to_string(matches) +
                  " match, " + std::to_string(refused) + " refused by both, " +
                  std::to_string(other) + " other");
  return table;
}

}  // namespace gnp::fuzzy::test

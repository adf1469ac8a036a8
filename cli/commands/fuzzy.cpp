// `gnp fuzzy eval FILE.fll|FILE.json [--grid N | --inputs FILE.fld] [--decimals D] [--out FILE]`:
// evaluates a fuzzy system and writes fuzzylite's FLD format (a header of the input then output
// variable names, then one row of values per input point).

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "fuzzy/compiled_engine.hpp"
#include "fuzzy/json_format.hpp"
#include "fuzzy/number_text.hpp"

namespace gnp::cli {
namespace {

struct fuzzy_eval_options {
  std::string system;
  int grid = -1;  ///< -1: not given
  std::string inputs;
  int decimals = 9;
  std::string out;
};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// One row of input values per line, like fuzzylite's `-d FILE`: `#` lines are comments, a first
// line that is not numeric is a header, a blank line gives a blank output line.
std::vector<std::vector<double>> read_inputs(const std::string& path, std::size_t count,
                                             std::vector<bool>& blank) {
  std::ifstream in(path);
  if (!in) throw input_error(path, "cannot open the file");
  std::vector<std::vector<double>> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    line = trim(line);
    if (!line.empty() && line.front() == '#') continue;
    if (line.empty()) {
      rows.emplace_back();
      blank.push_back(true);
      continue;
    }
    std::istringstream words(line);
    std::vector<double> row;
    bool numeric = true;
    std::string bad;
    for (std::string w; words >> w;) {
      const auto x = fuzzy::parse_number(w);
      if (!x) {
        numeric = false;
        bad = w;
        break;
      }
      row.push_back(*x);
    }
    if (!numeric) {
      if (rows.empty() && number == 1) continue;  // header
      throw input_error(path + ":" + std::to_string(number),
                        "expected a number, got '" + bad + "'");
    }
    if (row.size() < count)
      throw input_error(
          path + ":" + std::to_string(number),
          "expected " + std::to_string(count) + " input values, got " + std::to_string(row.size()));
    row.resize(count);
    rows.push_back(std::move(row));
    blank.push_back(false);
  }
  return rows;
}

int fuzzy_eval(const fuzzy_eval_options& o) {
  if (o.grid != -1 && !o.inputs.empty())
    throw input_error("--grid", "give either --grid or --inputs, not both");
  if (o.decimals < 0 || o.decimals > 17)
    throw input_error("--decimals", "must be in [0, 17], got " + std::to_string(o.decimals));
  const fuzzy::system s = fuzzy::load_system(o.system);
  const fuzzy::compiled_engine e(s);
  auto st = e.make_state();
  const std::size_t k = e.input_count();

  std::ofstream file;
  if (!o.out.empty()) {
    file.open(o.out);
    if (!file) throw input_error("--out", "cannot write '" + o.out + "'");
  }
  std::ostream& out = o.out.empty() ? std::cout : file;
  std::string header;
  for (const auto& v : s.inputs)
    header += (header.empty() ? "" : " ") + v.name;
  for (const auto& v : s.outputs)
    header += (header.empty() ? "" : " ") + v.name;
  out << header << "\n";

  std::vector<double> outputs(e.output_count());
  std::string row_text;
  auto write_row = [&](const std::vector<double>& row) {
    e.process(st, row.data(), outputs.data());
    row_text.clear();
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) row_text += ' ';
      row_text += fuzzy::format_fixed(row[i], o.decimals);
    }
    for (const double y : outputs) {
      row_text += ' ';
      row_text += fuzzy::format_fixed(y, o.decimals);
    }
    out << row_text << "\n";
  };

  if (!o.inputs.empty()) {
    std::vector<bool> blank;
    const auto rows = read_inputs(o.inputs, k, blank);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (blank[r])
        out << "\n";
      else
        write_row(rows[r]);
    }
  } else {
    const int n = o.grid == -1 ? 11 : o.grid;
    if (n < 1) throw input_error("--grid", "must be >= 1, got " + std::to_string(n));
    if (std::pow(static_cast<double>(n), static_cast<double>(k)) > 1e8)
      throw input_error("--grid", std::to_string(n) + "^" + std::to_string(k) +
                                      " points are too many (at most 1e8)");
    // fuzzylite's `-values N -scope EachVariable`: value i = min + i * range / (N - 1), the
    // last input varying fastest.
    const int resolution = n - 1;
    std::vector<int> index(k, 0);
    std::vector<double> row(k);
    while (true) {
      for (std::size_t i = 0; i < k; ++i) {
        const auto& v = s.inputs[i];
        row[i] = v.minimum + index[i] * (v.maximum - v.minimum) / std::max(1, resolution);
      }
      write_row(row);
      std::size_t i = k;
      bool done = true;
      while (i > 0) {
        --i;
        if (++index[i] <= resolution) {
          done = false;
          break;
        }
        index[i] = 0;
      }
      if (done) break;
    }
  }
  out.flush();
  if (!out) throw std::runtime_error("writing the results failed");
  return exit_ok;
}

[[maybe_unused]] const bool fuzzy_registered = [] {
  add_command(
      {"fuzzy", "Evaluate fuzzy systems (FLL or JSON)", 60, [](CLI::App& app) -> action {
         app.require_subcommand(1);
         CLI::App* eval =
             app.add_subcommand("eval", "Evaluate a system on a grid or on input rows; writes FLD");
         auto o = std::make_shared<fuzzy_eval_options>();
         eval->add_option("system", o->system, "the system, FILE.fll or FILE.json")->required();
         eval->add_option("--grid", o->grid,
                          "N values per input, like fuzzylite -values N -scope "
                          "EachVariable (default 11)");
         eval->add_option("--inputs", o->inputs,
                          "FLD file of input rows (a header line is optional)");
         eval->add_option("--decimals", o->decimals, "digits after the point (default 9)");
         eval->add_option("--out", o->out, "write here instead of standard output");
         return [o, eval] {
           if (eval->parsed()) return fuzzy_eval(*o);
           return exit_bad_input;
         };
       }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli

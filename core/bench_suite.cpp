#include "core/bench_suite.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <oneapi/tbb/version.h>

#include "core/experiment.hpp"
#include "core/json_io.hpp"

namespace gnp {

namespace {
std::vector<bench_suite>& storage() {
  static std::vector<bench_suite> all;
  return all;
}
}  // namespace

void add_bench_suite(bench_suite suite) {
  for (const auto& s : storage())
    if (s.id == suite.id) throw std::logic_error("bench suite '" + suite.id + "' added twice");
  storage().push_back(std::move(suite));
}

const std::vector<bench_suite>& bench_suites() {
  return storage();
}

nlohmann::json machine_info() {
  std::string cpu = "unknown";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  nlohmann::json j;
  j["cpu"] = cpu;
  j["hardware_threads"] = std::thread::hardware_concurrency();
#if defined(__clang__)
  j["compiler"] = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  j["compiler"] = std::string("g++ ") + __VERSION__;
#endif
#ifdef NDEBUG
  j["assertions"] = false;
#else
  j["assertions"] = true;
#endif
  j["tbb"] = TBB_VERSION_STRING;
  j["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  return j;
}

std::vector<std::map<std::string, double>> run_timed_experiment(const nlohmann::json& config,
                                                                int threads,
                                                                const std::string& label) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("gnp-bench-" + label + "-" + std::to_string(::getpid()) + "-" + std::to_string(threads));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "checkpoints");
  const auto resolved = resolve_config(config);
  write_file_atomic(dir / "config.json", dump_pretty(resolved));
  run_request req;
  req.settings.dir = dir;
  req.settings.quiet = true;
  req.threads = threads;
  make_experiment(resolved)->run(req);
  std::ifstream in(dir / "timing.csv");
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string cell; std::getline(hs, cell, ',');)
    names.push_back(cell);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, double> row;
    std::size_t k = 0;
    for (std::string cell; std::getline(ls, cell, ','); ++k)
      row[names.at(k)] = std::stod(cell);
    rows.push_back(std::move(row));
  }
  std::filesystem::remove_all(dir);
  return rows;
}

double median(std::vector<double> sample) {
  if (sample.empty()) throw std::logic_error("median of an empty sample");
  std::sort(sample.begin(), sample.end());
  const std::size_t n = sample.size();
  return n % 2 == 1 ? sample[n / 2] : 0.5 * (sample[n / 2 - 1] + sample[n / 2]);
}

}  // namespace gnp

#include "core/bench_suite.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <oneapi/tbb/version.h>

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

double median(std::vector<double> sample) {
  if (sample.empty()) throw std::logic_error("median of an empty sample");
  std::sort(sample.begin(), sample.end());
  const std::size_t n = sample.size();
  return n % 2 == 1 ? sample[n / 2] : 0.5 * (sample[n / 2 - 1] + sample[n / 2]);
}

}  // namespace gnp

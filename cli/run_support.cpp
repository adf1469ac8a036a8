#include "cli/run_support.hpp"

#include <ctime>

#include "core/error.hpp"
#include "core/experiment.hpp"
#include "core/json_io.hpp"

namespace gnp::cli {

nlohmann::json load_config(const std::string& file) {
  if (file.empty()) {
    try {
      return nlohmann::json::parse(embedded_default_config(), nullptr, true, true);
    } catch (const nlohmann::json::parse_error& e) {
      throw std::logic_error(std::string("embedded default config is not valid JSON: ") + e.what());
    }
  }
  return read_json_file(file);
}

nlohmann::json resolve_config_from(const nlohmann::json& raw, const std::string& where) {
  try {
    return resolve_config(raw);
  } catch (const input_error& e) {
    throw input_error(where + (e.where().empty() ? "" : ": " + e.where()), e.detail());
  }
}

std::filesystem::path default_run_directory() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "run-%Y%m%d-%H%M%S", &tm);
  return std::filesystem::path("runs") / buf;
}

}  // namespace gnp::cli

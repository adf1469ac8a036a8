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

void prepare_run_directory(const std::filesystem::path& dir) {
  if (std::filesystem::exists(dir / "config.json") || std::filesystem::exists(dir / "checkpoints"))
    throw input_error("--out", dir.string() +
                                   " already holds a run; continue it with `gnp resume " +
                                   dir.string() + "` or choose another directory");
  std::error_code ec;
  std::filesystem::create_directories(dir / "checkpoints", ec);
  if (ec) throw input_error("--out", "cannot create " + dir.string() + ": " + ec.message());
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

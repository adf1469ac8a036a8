#include "control/shipped_systems.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "fuzzy/fll.hpp"
#include "fuzzy/json_format.hpp"

namespace gnp::control {

std::string_view shipped_text(std::string_view path) noexcept {
  std::string_view p = path;
  while (p.substr(0, 2) == "./")
    p.remove_prefix(2);
  for (const shipped_file& f : shipped_fuzzy_files())
    if (f.path == p) return f.text;
  return {};
}

fuzzy::system load_fuzzy_system(const std::string& path) {
  if (path.empty()) throw input_error("", "empty fuzzy system path");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    const std::string_view text = shipped_text(path);
    if (!text.empty()) return fuzzy::parse_fll(text, path);
  }
  return fuzzy::load_system(path);
}

}  // namespace gnp::control

#include "cli/flag_values.hpp"

#include <iostream>

#include "control/model_store.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"

namespace gnp::cli {

nlohmann::json plugin_flag(const std::string& text, const std::string& flag) {
  if (text.empty() || text.front() != '{') return text;
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // Not only syntax errors: a number no double holds (1e400) is an out_of_range error.
    throw input_error(flag, "not a plug-in id or valid JSON: " + json_error_text(e));
  }
}

sim::controller_ptr controller_flag(const nlohmann::json& resolved) {
  sim::controller_ptr c = sim::controller_registry().create(resolved, "--controller");
  control::model_store models({}, &std::cerr);
  c->bind_models(models);
  return c;
}

sim::world_def world_flag(const std::string& file) {
  if (file.empty()) return sim::world_def{};
  try {
    return sim::world_def_from_json(read_json_file(file), "world");
  } catch (const input_error& e) {
    throw input_error(file, e.what());
  }
}

}  // namespace gnp::cli

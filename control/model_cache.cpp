#include "control/model_cache.hpp"

#include <chrono>
#include <map>
#include <mutex>
#include <ostream>

#include "control/model.hpp"
#include "core/document_seal.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/sha256.hpp"

namespace gnp::control {
namespace {

struct cache_state {
  std::mutex mutex;
  std::filesystem::path dir;
  std::ostream* log = nullptr;
  struct entry {
    std::string file_name;
    nlohmann::json model;
  };
  std::map<std::string, entry> models;  // by key
};

cache_state& state() {
  static cache_state s;
  return s;
}

std::string file_name_of(const train_config& config, const std::string& key) {
  return config.controller.at("id").get<std::string>() + "-" + key.substr(0, 16) + ".json";
}

// A cached file is used only when it records the same key: a file from another config under a
// colliding name, or a damaged one, is retrained rather than trusted.
bool usable(const nlohmann::json& model, const std::string& key) {
  if (!model.is_object() || !model.contains("training")) return false;
  const auto& t = model.at("training");
  return t.is_object() && t.value("config_sha256", "") == key;
}

}  // namespace

void set_model_cache_directory(const std::filesystem::path& dir) {
  std::lock_guard lock(state().mutex);
  state().dir = dir;
}

void set_model_log(std::ostream* log) {
  std::lock_guard lock(state().mutex);
  state().log = log;
}

std::string model_key(const train_config& config) {
  return sha256_hex(config.resolved.dump());
}

nlohmann::json cached_model(const train_config& config) {
  auto& s = state();
  const std::string key = model_key(config);
  const std::string name = file_name_of(config, key);
  std::lock_guard lock(s.mutex);
  if (const auto it = s.models.find(key); it != s.models.end()) return it->second.model;
  if (!s.dir.empty()) {
    const auto file = s.dir / name;
    if (std::filesystem::exists(file)) {
      nlohmann::json model;
      try {
        model = read_json_file(file);
      } catch (const input_error&) {
        model = nullptr;
      }
      if (usable(model, key)) {
        s.models.emplace(key, cache_state::entry{name, model});
        return model;
      }
      if (s.log != nullptr)
        *s.log << "gnp: " << file.string() << " does not hold this model; training it again\n";
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (s.log != nullptr)
    *s.log << "gnp: training node model " << config.controller.at("id").get<std::string>() << " ("
           << config.steps << " steps, seed " << config.seed << ")" << std::flush;
  train_result r = train(config, config.seed);
  r.model["training"]["config_sha256"] = key;
  seal_document(r.model);
  if (s.log != nullptr) {
    const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
    *s.log << ": " << dt.count() << " s\n";
  }
  if (!s.dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(s.dir, ec);
    if (!ec) write_file_atomic(s.dir / name, dump_pretty(r.model));
  }
  s.models.emplace(key, cache_state::entry{name, r.model});
  return r.model;
}

void forget_models() {
  std::lock_guard lock(state().mutex);
  state().models.clear();
}

std::vector<std::filesystem::path> save_models(const std::filesystem::path& dir) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  std::vector<std::filesystem::path> written;
  if (s.models.empty()) return written;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw input_error(dir.string(), "cannot create the model directory: " + ec.message());
  for (const auto& [key, e] : s.models) {
    const auto file = dir / e.file_name;
    if (std::filesystem::exists(file)) continue;
    write_file_atomic(file, dump_pretty(e.model));
    written.push_back(file);
  }
  return written;
}

namespace {
[[maybe_unused]] const bool model_cache_registered = [] {
  gnp::param_spec train_spec;
  train_spec.name = "train";
  train_spec.type = gnp::param_type::any;
  train_spec.required = true;
  train_spec.doc = "training config of the model (as for gnp train), inline";
  sim::controller_registry().add(
      {"trained", "a controller trained from the given config before use (cached by config hash)",
       gnp::schema({train_spec})
           .string("mode", "greedy", {"greedy", "learning"},
                   "greedy: frozen; learning: keeps learning during each evaluation"),
       [](const nlohmann::json& p) -> sim::controller_ptr {
         const train_config config = train_config::from_json(p.at("train"), "train");
         const std::string mode = p.at("mode").get<std::string>();
         return model_controller(cached_model(config), "train", mode == "greedy" ? "" : mode);
       },
       [](nlohmann::json p, const std::string& path) {
         p["train"] = train_config::from_json(p.at("train"), join_path(path, "train")).resolved;
         return p;
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::control

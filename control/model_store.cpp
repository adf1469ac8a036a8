#include "control/model_store.hpp"

#include <chrono>
#include <ostream>
#include <sstream>

#include "core/document_seal.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/sha256.hpp"

namespace gnp::control {
namespace {

std::string file_name_of(const train_config& config, const std::string& key) {
  return config.controller.at("id").get<std::string>() + "-" + key.substr(0, 16) + ".json";
}

// A file is used only when it records the same key: a file from another config under a
// colliding name, or a damaged one, is trained again rather than trusted.
bool usable(const nlohmann::json& model, const std::string& key) {
  if (!model.is_object() || !model.contains("training")) return false;
  const auto& t = model.at("training");
  return t.is_object() && t.value("config_sha256", "") == key;
}

}  // namespace

std::string model_key(const train_config& config) {
  return sha256_hex(config.resolved.dump());
}

model_store::model_store(std::filesystem::path dir, std::ostream* log, model_source* upstream)
    : m_dir(std::move(dir)), m_log(log), m_upstream(upstream) {}

const nlohmann::json& model_store::model(const nlohmann::json& training) {
  return model(train_config::from_json(training, "train"));
}

const nlohmann::json& model_store::model(const train_config& config) {
  const std::string key = model_key(config);
  entry* e = nullptr;
  {
    const std::lock_guard lock(m_mutex);
    auto& slot = m_entries[key];
    if (!slot) slot = std::make_unique<entry>();
    e = slot.get();
  }
  // A failure leaves the flag unset, so the next asker tries again.
  std::call_once(e->once, [&] { e->model = make(config, key); });
  return e->model;
}

std::uint64_t model_store::trained_count() const {
  const std::lock_guard lock(m_mutex);
  return m_trained;
}

void model_store::report(const std::string& text) {
  if (m_log == nullptr) return;
  const std::lock_guard lock(m_log_mutex);
  *m_log << text << std::flush;
}

nlohmann::json model_store::make(const train_config& config, const std::string& key) {
  const std::filesystem::path file = m_dir.empty() ? m_dir : m_dir / file_name_of(config, key);
  if (!file.empty() && std::filesystem::exists(file)) {
    nlohmann::json model;
    try {
      model = read_json_file(file);
    } catch (const input_error&) {
      model = nullptr;
    }
    if (usable(model, key)) return model;
    report("gnp: " + file.string() + " does not hold this model; training it again\n");
  }
  nlohmann::json model;
  if (m_upstream != nullptr) {
    model = m_upstream->model(config.resolved);
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    train_result r = train(config, config.seed);
    r.model["training"]["config_sha256"] = key;
    seal_document(r.model);
    const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
    std::ostringstream text;
    text << "gnp: training node model " << config.controller.at("id").get<std::string>() << " ("
         << config.steps << " steps, seed " << config.seed;
    if (config.candidates > 1)
      text << "; best of " << config.candidates << " runs: seed " << r.chosen_seed;
    text << "): " << dt.count() << " s\n";
    report(text.str());
    model = std::move(r.model);
    const std::lock_guard lock(m_mutex);
    ++m_trained;
  }
  if (!file.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(m_dir, ec);
    if (ec) throw input_error(m_dir.string(), "cannot create the model directory: " + ec.message());
    write_file_atomic(file, dump_pretty(model));
  }
  return model;
}

}  // namespace gnp::control

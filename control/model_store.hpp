#pragma once
// Trained node models, owned by whoever runs them: a run, a comparison, a command that tests a
// run's individuals. A `trained` controller (control/trained_controller.hpp) names a training
// config instead of a model file and gets its model from the store it is bound to
// (core/model_source.hpp); nothing is trained while a config is resolved or validated.
//
// A model is keyed by the SHA-256 of its resolved training config (seed included), so the same
// config always means the same model, bit for bit (training is deterministic). Lookup order:
//   1. models this store already holds;
//   2. `DIR/<controller>-<hash16>.json` when the store has a directory (a run's `models/`),
//      checked against the full hash it records (a foreign or damaged file is trained again);
//   3. the upstream store when there is one (a comparison's shared `models/`, so that the runs of
//      one seed train each node once), the model then copied into DIR;
//   4. training, written to DIR when the store has one.
// Each model is made at most once per store: threads asking for the same model wait for the one
// that makes it; lookups of other models wait for nothing but a map lookup.
//
//   gnp::control::model_store models(run_dir / "models", &std::cerr);
//   space.bind_models(models);

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/trainer.hpp"
#include "core/model_source.hpp"

namespace gnp::control {

/// The SHA-256 (hex) that keys a resolved training config.
std::string model_key(const train_config& config);

class model_store final : public model_source {
 public:
  /// `dir`: where models are read and written (empty: memory only). `log`: where training is
  /// reported (null: silent). `upstream`: asked before training (null: none); it must outlive
  /// this store.
  explicit model_store(std::filesystem::path dir = {}, std::ostream* log = nullptr,
                       model_source* upstream = nullptr);
  model_store(const model_store&) = delete;
  model_store& operator=(const model_store&) = delete;

  const nlohmann::json& model(const nlohmann::json& training) override;
  const nlohmann::json& model(const train_config& config);

  const std::filesystem::path& directory() const noexcept { return m_dir; }
  /// Models this store trained itself (not read from its directory or from upstream).
  std::uint64_t trained_count() const;

 private:
  struct entry {
    std::once_flag once;
    nlohmann::json model;
  };
  nlohmann::json make(const train_config& config, const std::string& key);
  void report(const std::string& text);

  std::filesystem::path m_dir;
  std::ostream* m_log;
  model_source* m_upstream;
  mutable std::mutex m_mutex;  ///< guards m_entries and m_trained only, never a lookup's work
  std::map<std::string, std::unique_ptr<entry>> m_entries;
  std::uint64_t m_trained = 0;
  std::mutex m_log_mutex;
};

}  // namespace gnp::control

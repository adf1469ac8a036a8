#pragma once
// Trained models: a JSON document that names a controller (id and parameters) and holds its
// learned state, so it can be rebuilt ready to drive.
//
//   {"format": "gnp.model", "version": 1,
//    "controller": {"id": "fuzzy-rl", "params": {..., "mode": "greedy"}},
//    "state": {...},          the controller's to_json(), e.g. the fuzzy Q-table
//    "training": {...}}       how it was trained (config, seed, steps, curve summary); optional
//
//   gnp::sim::controller_ptr c = gnp::control::load_model("models/fuzzy-rl.json");
//
// The `model` controller id builds one from a file inside configs and on the command line:
//   {"id": "model", "params": {"file": "models/fuzzy-rl.json", "mode": "learning"}}
// where `mode` (optional) overrides the saved mode of a learning controller ("greedy" or
// "learning").

#include <string>

#include <nlohmann/json.hpp>

#include "sim/controller.hpp"

namespace gnp::control {

inline constexpr const char* model_format = "gnp.model";
/// Version 2 adds `content_sha256` (core/document_seal.hpp), checked on load; version 1 models,
/// which have none, still load.
inline constexpr int model_version = 2;

/// The model document of controller `c` built from `controller_spec` (a resolved plug-in
/// reference), with `training` (may be null) attached.
nlohmann::json make_model(const nlohmann::json& controller_spec, const sim::controller& c,
                          const nlohmann::json& training);

/// The controller a model document describes, with its state restored. `mode`, when not empty,
/// replaces the controller's `mode` parameter. Throws `gnp::input_error` prefixed by `where`
/// (the file) naming the field: `m.json: format: expected "gnp.model"`, `m.json:
/// state.table.rules: expected 7, got 5`, `m.json: controller.params.partition: ...`.
sim::controller_ptr model_controller(const nlohmann::json& model, const std::string& where,
                                     const std::string& mode = "");

/// Reads a model file and builds its controller (see model_controller).
sim::controller_ptr load_model(const std::string& path, const std::string& mode = "");

}  // namespace gnp::control

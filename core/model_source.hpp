#pragma once
// Where plug-ins that drive a trained model get it: a run binds its genome space (and any
// controller it builds) to one model source before the first evaluation, never while a config is
// resolved or validated. control::model_store is the implementation: it loads a model from the
// run's `models/` directory or trains it there, once per training config however many threads ask.
//
// A plug-in that needs a model overrides `bind_models` (sim::controller, evo::node_function) and
// asks for it by its resolved training config (a `gnp train` config):
//
//   void bind_models(gnp::model_source& models) override {
//     m_inner = make_controller(models.model(m_training));
//   }

#include <nlohmann/json.hpp>

namespace gnp {

class model_source {
 public:
  virtual ~model_source() = default;
  /// The model document trained from `training` (a resolved training config, seed included).
  /// The reference stays valid as long as the source. Throws input_error naming `training` when
  /// the config is refused.
  virtual const nlohmann::json& model(const nlohmann::json& training) = 0;

 protected:
  model_source() = default;
  model_source(const model_source&) = default;
  model_source& operator=(const model_source&) = default;
};

}  // namespace gnp

#include "control/trained_controller.hpp"

#include <stdexcept>

#include "control/model.hpp"
#include "control/trainer.hpp"
#include "core/error.hpp"
#include "core/schema.hpp"

namespace gnp::control {

trained_controller::trained_controller(nlohmann::json training, std::string mode)
    : m_training(std::move(training)), m_mode(std::move(mode)) {}

trained_controller::trained_controller(const trained_controller& other)
    : sim::controller(other),
      m_training(other.m_training),
      m_mode(other.m_mode),
      m_inner(other.m_inner ? other.m_inner->clone() : nullptr) {}

void trained_controller::bind_models(model_source& models) {
  m_inner = model_controller(models.model(m_training), "train", m_mode == "greedy" ? "" : m_mode);
}

sim::controller_ptr trained_controller::clone() const {
  return std::make_unique<trained_controller>(*this);
}

sim::controller& trained_controller::inner() const {
  if (!m_inner)
    throw std::logic_error(
        "a trained controller was driven before it was bound to a model store "
        "(control/model_store.hpp)");
  return *m_inner;
}

namespace {
[[maybe_unused]] const bool trained_controller_registered = [] {
  gnp::param_spec train_spec;
  train_spec.name = "train";
  train_spec.type = gnp::param_type::any;
  train_spec.required = true;
  train_spec.doc = "training config of the model (as for gnp train), inline";
  sim::controller_registry().add(
      {"trained",
       "a controller trained from the given config (by the run's model store, keyed by config "
       "hash)",
       gnp::schema({train_spec})
           .string("mode", "greedy", {"greedy", "learning"},
                   "greedy: frozen; learning: keeps learning during each evaluation"),
       [](const nlohmann::json& p) -> sim::controller_ptr {
         const train_config config = train_config::from_json(p.at("train"), "train");
         return std::make_unique<trained_controller>(config.resolved,
                                                     p.at("mode").get<std::string>());
       },
       [](nlohmann::json p, const std::string& path) {
         p["train"] = train_config::from_json(p.at("train"), join_path(path, "train")).resolved;
         return p;
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::control

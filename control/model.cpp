#include "control/model.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "control/trained_controller.hpp"
#include "core/document_seal.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"

namespace gnp::control {

nlohmann::json make_model(const nlohmann::json& controller_spec, const sim::controller& c,
                          const nlohmann::json& training) {
  nlohmann::json m = {{"format", model_format},
                      {"version", model_version},
                      {"controller", controller_spec},
                      {"state", c.to_json()}};
  if (!training.is_null()) m["training"] = training;
  seal_document(m);
  return m;
}

sim::controller_ptr model_controller(const nlohmann::json& model, const std::string& where,
                                     const std::string& mode) {
  auto fail = [&](const std::string& field, const std::string& what) {
    return input_error(where.empty() ? field : where + ": " + field, what);
  };
  if (!model.is_object()) throw fail("", "a model must be a JSON object");
  const auto format = model.find("format");
  if (format == model.end() || *format != model_format)
    throw fail("format", std::string("expected \"") + model_format + "\"");
  const auto version = model.find("version");
  if (version == model.end() || !version->is_number_integer() || version->get<int>() < 1 ||
      version->get<int>() > model_version)
    throw fail("version", "expected 1 to " + std::to_string(model_version));
  // A model changed after it was written (a flipped digit of a table) is refused.
  if (version->get<int>() >= 2) check_document_seal(model, where.empty() ? "model" : where);
  const auto spec = model.find("controller");
  if (spec == model.end()) throw fail("controller", "missing");
  nlohmann::json controller = *spec;
  if (!mode.empty()) {
    if (!controller.is_object() || !controller.contains("params") ||
        !controller["params"].is_object() || !controller["params"].contains("mode"))
      throw fail("controller", "not a learning controller; it has no mode to set");
    controller["params"]["mode"] = mode;
  }
  sim::controller_ptr c;
  try {
    c = sim::controller_registry().create(controller, "controller");
  } catch (const input_error& e) {
    throw input_error(where, e.what());
  }
  // A `trained` controller gets its model from a run's model store; a model file holds the
  // trained model itself.
  if (dynamic_cast<const trained_controller*>(c.get()) != nullptr)
    throw fail("controller",
               "a model holds a trained controller's model, not a `trained` "
               "controller (whose model a run trains)");
  const auto state = model.find("state");
  try {
    c->from_json(state == model.end() ? nlohmann::json() : *state);
  } catch (const input_error& e) {
    throw input_error(where, e.what());
  }
  return c;
}

namespace {
// The model files being loaded on this thread, outermost first. A model whose controller is a
// `model` naming a file already here would load itself until the stack overflows.
thread_local std::vector<std::filesystem::path> loading;
}  // namespace

sim::controller_ptr load_model(const std::string& path, const std::string& mode) {
  std::error_code ec;
  std::filesystem::path file = std::filesystem::weakly_canonical(path, ec);
  if (ec) file = path;
  if (std::find(loading.begin(), loading.end(), file) != loading.end())
    throw input_error(path, "the model loads itself (through `model` controllers)");
  loading.push_back(file);
  struct pop {
    ~pop() { loading.pop_back(); }
  } done;
  return model_controller(read_json_file(path), path, mode);
}

namespace {
[[maybe_unused]] const bool model_registered = [] {
  gnp::param_spec file;
  file.name = "file";
  file.type = gnp::param_type::string;
  file.required = true;
  file.doc = "model file written by gnp train";
  sim::controller_registry().add(
      {"model", "a trained controller loaded from a model file (gnp train --out)",
       gnp::schema({file}).string("mode", "", {"", "greedy", "learning"},
                                  "override the saved mode: greedy or learning (empty: keep)"),
       [](const nlohmann::json& p) -> sim::controller_ptr {
         try {
           return load_model(p.at("file").get<std::string>(), p.at("mode").get<std::string>());
         } catch (const input_error& e) {
           throw input_error("file", e.what());
         }
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::control

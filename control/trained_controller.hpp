#pragma once
// The `trained` controller: a controller trained from a training config named inline, e.g. a
// GNP node library entry
//
//   {"id": "trained", "params": {"train": {...a gnp train config...}, "mode": "greedy"}}
//
// Building one checks the training config and trains nothing: the model comes when the controller
// is bound to a model store (control/model_store.hpp), which a run does before its first
// generation. `mode` "learning" lets the node keep learning on line during an evaluation (each
// evaluation starts again from the trained table: the learned changes live in the evaluation's
// copy). Driving an unbound one is a programming error (std::logic_error).

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/controller.hpp"

namespace gnp::control {

class trained_controller final : public sim::controller {
 public:
  /// `training`: a resolved training config; `mode`: "greedy" or "learning".
  trained_controller(nlohmann::json training, std::string mode);
  trained_controller(const trained_controller& other);
  trained_controller& operator=(const trained_controller&) = delete;

  void bind_models(model_source& models) override;
  bool bound() const noexcept { return m_inner != nullptr; }

  void reset(const sim::episode_context& ctx) override { inner().reset(ctx); }
  sim::command act(const sim::observation& obs) override { return inner().act(obs); }
  bool learns() const override { return inner().learns(); }
  void learn(const sim::observation& next, double reward) override { inner().learn(next, reward); }
  void end_episode(const sim::observation& last) override { inner().end_episode(last); }
  sim::controller_ptr clone() const override;
  std::string describe_last_action() const override { return inner().describe_last_action(); }
  nlohmann::json to_json() const override { return inner().to_json(); }
  void from_json(const nlohmann::json& state) override { inner().from_json(state); }

 private:
  sim::controller& inner() const;

  nlohmann::json m_training;
  std::string m_mode;
  sim::controller_ptr m_inner;  ///< null until bound
};

}  // namespace gnp::control

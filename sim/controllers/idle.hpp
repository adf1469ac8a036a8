#pragma once
// `idle`: both wheels stopped, always. A baseline for metrics and a check of the physics.

#include "sim/controller.hpp"

namespace gnp::sim {

class idle_controller final : public controller {
 public:
  void reset(const episode_context&) override {}
  command act(const observation&) override { return command::stop(); }
  controller_ptr clone() const override { return std::make_unique<idle_controller>(*this); }
};

}  // namespace gnp::sim

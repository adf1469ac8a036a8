#pragma once
// The parameters shared by the learning controllers (`rl-fuzzified`, `fuzzy-rl`,
// `fuzzy-rl-avoid`, `fuzzy-rl-multi`), as registered in sim::controller_registry():
//
//   partition  FLL file: the input variables (the fuzzy partition of the state, see
//              fuzzy_partition.hpp) and the candidate actions (Constant terms of the outputs
//              `steering` and optionally `speed`, see action_set.hpp)
//   mode       "greedy": act greedily on the learned table, learn nothing (the default);
//              "learning": explore with the learner's policy and learn online from the episode's
//              reward (sim::controller::learn)
//   speed_mps  forward speed, m/s, when the file lists no speed actions (default 0.8)
//   learner    rl::learner_params JSON: alpha, gamma, lambda, traces, initial_q, policy (with
//              its epsilon schedule); see rl/learner_params.hpp
//
// The partition and the action set are read once per controller built and shared (immutable)
// by its clones.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "control/action_set.hpp"
#include "control/fuzzy_partition.hpp"
#include "core/schema.hpp"
#include "rl/learner_params.hpp"

namespace gnp::control {

enum class rl_mode { greedy, learning };

struct rl_controller_params {
  std::string partition_file;
  std::shared_ptr<const fuzzy_partition> partition;
  std::shared_ptr<const action_set> actions;
  rl_mode mode = rl_mode::greedy;
  double speed_mps = 0.8;
  rl::learner_params learner;

  /// The schema above, with `default_partition` as the default of `partition`.
  static gnp::schema schema(const std::string& default_partition);
  /// Reads resolved parameters, loading the partition file; throws `gnp::input_error` naming the
  /// parameter (`partition: configs/fuzzy/x.fll:3: ...`, `learner.alpha: ...`).
  static rl_controller_params parse(const nlohmann::json& resolved);
};

}  // namespace gnp::control

#pragma once
// The parameters shared by the tabular control learners (Sarsa, Q-learning, Expected Sarsa,
// Sarsa(lambda), Q(lambda)) and by fuzzy Q-learning.
//
// JSON (every key optional, unknown keys refused):
//   {"alpha": 0.1,            step size, (0, 1]
//    "gamma": 0.9,            discount, [0, 1]
//    "lambda": 0.0,           trace decay, [0, 1] (learners with traces only)
//    "traces": "accumulating" | "replacing",
//    "trace_cutoff": 1e-12,   traces at or below this are dropped, >= 0
//    "initial_q": 0.0,        every table entry's starting value
//    "policy": {...}}         see rl/policy.hpp

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rl/eligibility_traces.hpp"
#include "rl/policy.hpp"

namespace gnp::rl {

struct learner_params {
  double alpha = 0.1;
  double gamma = 0.9;
  double lambda = 0.0;
  trace_kind traces = trace_kind::accumulating;
  double trace_cutoff = 1e-12;
  double initial_q = 0.0;
  rl::policy policy;

  /// Throws gnp::input_error naming `path.field` for a value out of range.
  void validate(const std::string& path = "") const;
  /// Reads and validates; throws gnp::input_error naming `path.field`.
  static learner_params parse(const nlohmann::json& j, const std::string& path = "");

  friend bool operator==(const learner_params&, const learner_params&) = default;
};

void to_json(nlohmann::json& j, const learner_params& p);
void from_json(const nlohmann::json& j, learner_params& p);

/// alpha in (0, 1], else gnp::input_error at `where`.
void check_alpha(double alpha, const std::string& where);
/// v in [0, 1], else gnp::input_error at `where`.
void check_unit(double v, const std::string& where);

}  // namespace gnp::rl

#include "rl/learner_params.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {

using nlohmann::json;

static std::string show(double v) {
  return json(v).dump();
}

void check_alpha(double alpha, const std::string& where) {
  if (!(alpha > 0 && alpha <= 1)) throw input_error(where, "must be in (0, 1], got " + show(alpha));
}

void check_unit(double v, const std::string& where) {
  if (!(v >= 0 && v <= 1)) throw input_error(where, "must be in [0, 1], got " + show(v));
}

void learner_params::validate(const std::string& path) const {
  check_alpha(alpha, join_path(path, "alpha"));
  check_unit(gamma, join_path(path, "gamma"));
  check_unit(lambda, join_path(path, "lambda"));
  if (!(trace_cutoff >= 0 && std::isfinite(trace_cutoff)))
    throw input_error(join_path(path, "trace_cutoff"), "must be >= 0, got " + show(trace_cutoff));
  if (!std::isfinite(initial_q))
    throw input_error(join_path(path, "initial_q"), "must be finite, got " + show(initial_q));
}

learner_params learner_params::parse(const json& j, const std::string& path) {
  learner_params p;
  if (j.is_null()) return p;
  if (!j.is_object()) throw input_error(path, "must be an object, got " + j.dump());
  // Named, not a structured binding: clang before 16 cannot capture a binding in a lambda.
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    const json& value = item.value();
    const std::string where = join_path(path, key);
    auto number = [&]() {
      if (!value.is_number()) throw input_error(where, "must be a number, got " + value.dump());
      return value.get<double>();
    };
    if (key == "alpha")
      p.alpha = number();
    else if (key == "gamma")
      p.gamma = number();
    else if (key == "lambda")
      p.lambda = number();
    else if (key == "trace_cutoff")
      p.trace_cutoff = number();
    else if (key == "initial_q")
      p.initial_q = number();
    else if (key == "traces") {
      if (!value.is_string()) throw input_error(where, "must be a string, got " + value.dump());
      p.traces = parse_trace_kind(value.get<std::string>(), where);
    } else if (key == "policy")
      p.policy = policy::parse(value, where);
    else
      throw input_error(where, "unknown key");
  }
  p.validate(path);
  return p;
}

void to_json(json& j, const learner_params& p) {
  j = json{{"alpha", p.alpha},
           {"gamma", p.gamma},
           {"lambda", p.lambda},
           {"traces", to_string(p.traces)},
           {"trace_cutoff", p.trace_cutoff},
           {"initial_q", p.initial_q},
           {"policy", p.policy}};
}

void from_json(const json& j, learner_params& p) {
  p = learner_params::parse(j);
}

}  // namespace gnp::rl

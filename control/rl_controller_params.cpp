#include "control/rl_controller_params.hpp"

#include "control/shipped_systems.hpp"
#include "core/error.hpp"

namespace gnp::control {

gnp::schema rl_controller_params::schema(const std::string& default_partition) {
  return gnp::schema()
      .string("partition", default_partition, {},
              "FLL file: input partition (sensor inputs) and candidate actions (Constant terms of "
              "steering and speed)")
      .string("mode", "greedy", {"greedy", "learning"},
              "greedy: act on the learned table; learning: explore and learn online")
      .number("speed_mps", 0.8, -1.0, 1.0,
              "forward speed when the partition file lists no speed actions, m/s")
      .any("learner", nlohmann::json::object(),
           "learner parameters: alpha, gamma, lambda, traces, initial_q, policy");
}

rl_controller_params rl_controller_params::parse(const nlohmann::json& p) {
  rl_controller_params out;
  out.partition_file = p.at("partition").get<std::string>();
  try {
    const fuzzy::system s = load_fuzzy_system(out.partition_file);
    out.partition = std::make_shared<const fuzzy_partition>(s, out.partition_file);
    out.actions = std::make_shared<const action_set>(action_set::parse(s, out.partition_file));
  } catch (const input_error& e) {
    throw input_error("partition", e.what());
  }
  out.mode = p.at("mode").get<std::string>() == "learning" ? rl_mode::learning : rl_mode::greedy;
  out.speed_mps = p.at("speed_mps").get<double>();
  out.learner = rl::learner_params::parse(p.at("learner"), "learner");
  return out;
}

}  // namespace gnp::control

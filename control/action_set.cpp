#include "control/action_set.hpp"

#include "core/error.hpp"

namespace gnp::control {

std::string action_set::name(std::size_t action) const {
  std::string out = "steering " + steering_names[action % steering_deg.size()];
  if (has_speed()) out += ", speed " + speed_names[action / steering_deg.size()];
  return out;
}

action_set action_set::parse(const fuzzy::system& s, const std::string& where) {
  action_set a;
  bool steering = false;
  for (const auto& out : s.outputs) {
    const std::string var = "OutputVariable " + out.name;
    std::vector<double>* values = nullptr;
    std::vector<std::string>* names = nullptr;
    if (out.name == "steering") {
      values = &a.steering_deg;
      names = &a.steering_names;
      steering = true;
    } else if (out.name == "speed") {
      values = &a.speed_mps;
      names = &a.speed_names;
    } else {
      throw input_error(where, var + ": expected only the outputs steering and speed");
    }
    if (out.terms.empty()) throw input_error(where, var + ": has no terms (candidate actions)");
    for (const auto& t : out.terms) {
      if (t.kind() != fuzzy::term_kind::constant)
        throw input_error(
            where, var + ": term " + t.name() + ": candidate actions must be Constant terms");
      values->push_back(t.parameters().at(0));
      names->push_back(t.name());
    }
  }
  if (!steering) throw input_error(where, "no OutputVariable steering (the candidate actions)");
  return a;
}

}  // namespace gnp::control

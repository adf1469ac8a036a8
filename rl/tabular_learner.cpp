#include "rl/tabular_learner.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {

using nlohmann::json;

tabular_learner::tabular_learner(std::size_t states, std::size_t actions,
                                 const learner_params& params)
    : m_params(params) {
  params.validate();
  m_q = q_table(states, actions, params.initial_q);
}

json tabular_learner::save() const {
  return json{{"params", m_params}, {"q", m_q}};
}

void tabular_learner::load(const json& j, const std::string& path) {
  if (!j.is_object()) throw input_error(path, "must be an object");
  const auto p = j.find("params");
  if (p == j.end()) throw input_error(join_path(path, "params"), "missing");
  const auto q = j.find("q");
  if (q == j.end()) throw input_error(join_path(path, "q"), "missing");
  learner_params params = learner_params::parse(*p, join_path(path, "params"));
  q_table table = q_table::parse(*q, join_path(path, "q"));
  if (table.states() != m_q.states())
    throw input_error(
        join_path(join_path(path, "q"), "states"),
        "expected " + std::to_string(m_q.states()) + ", got " + std::to_string(table.states()));
  if (table.actions() != m_q.actions())
    throw input_error(
        join_path(join_path(path, "q"), "actions"),
        "expected " + std::to_string(m_q.actions()) + ", got " + std::to_string(table.actions()));
  m_params = std::move(params);
  m_q = std::move(table);
}

}  // namespace gnp::rl

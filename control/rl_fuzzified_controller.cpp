#include "control/rl_fuzzified_controller.hpp"

namespace gnp::control {

rl_fuzzified_controller::rl_fuzzified_controller(const rl_controller_params& p)
    : learning_controller(p), m_q(p.partition->rules(), p.actions->size(), p.learner) {}

sim::command rl_fuzzified_controller::choose(bool explore) {
  m_action = explore ? m_q.select_action(m_state, m_rng) : m_q.greedy_action(m_state, m_rng);
  return sim::command::steer(m_actions->speed(m_action, m_speed_mps),
                             m_actions->steering(m_action));
}

void rl_fuzzified_controller::update(const sim::observation& next, double reward, bool terminal) {
  const std::size_t s2 = m_partition.winner(next);
  if (terminal)
    m_q.update_terminal(m_state, m_action, reward);
  else
    m_q.update(m_state, m_action, reward, s2);
  m_state = s2;
}

namespace {
[[maybe_unused]] const bool rl_fuzzified_controller_registered = [] {
  sim::controller_registry().add(
      {"rl-fuzzified",
       "RL with fuzzified input: Q-learning on the winning fuzzy term of the ball angle, actions "
       "discrete steering angles",
       rl_controller_params::schema("configs/fuzzy/rl-pursuit.fll"),
       [](const nlohmann::json& p) -> sim::controller_ptr {
         return std::make_unique<rl_fuzzified_controller>(rl_controller_params::parse(p));
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::control

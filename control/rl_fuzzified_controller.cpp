#include "control/rl_fuzzified_controller.hpp"

namespace gnp::control {

rl_fuzzified_controller::rl_fuzzified_controller(const rl_controller_params& p)
    : m_partition(*p.partition),
      m_actions(p.actions),
      m_q(p.partition->rules(), p.actions->size(), p.learner),
      m_mode(p.mode),
      m_speed_mps(p.speed_mps) {}

void rl_fuzzified_controller::reset(const sim::episode_context& ctx) {
  m_rng = gnp::rng::stream(ctx.seed, {ctx.episode_index, gnp::tag("controller")});
  m_cached = false;
}

sim::command rl_fuzzified_controller::act(const sim::observation& obs) {
  if (!m_cached || obs.step != m_cached_step) m_state = m_partition.winner(obs);
  m_cached = false;
  m_action = m_mode == rl_mode::learning ? m_q.select_action(m_state, m_rng)
                                         : m_q.greedy_action(m_state, m_rng);
  return sim::command::steer(m_actions->speed(m_action, m_speed_mps),
                             m_actions->steering(m_action));
}

void rl_fuzzified_controller::learn(const sim::observation& next, double reward) {
  if (m_mode != rl_mode::learning) return;
  const std::size_t s2 = m_partition.winner(next);
  const sim::step_events& ev = next.events;
  if (ev.episode_end && ev.ball_reached && !ev.ball_respawned)
    m_q.update_terminal(m_state, m_action, reward);
  else
    m_q.update(m_state, m_action, reward, s2);
  m_state = s2;
  m_cached = true;
  m_cached_step = next.step;
}

void rl_fuzzified_controller::end_episode(const sim::observation&) {
  m_cached = false;
  if (m_mode == rl_mode::learning) m_q.end_episode();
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

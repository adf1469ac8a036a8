#include "control/fuzzy_rl_controller.hpp"

#include <cstdio>
#include <utility>

namespace gnp::control {
namespace {

std::vector<double> candidate_values(const fuzzy_partition& part, const action_set& a) {
  const std::size_t outputs = a.has_speed() ? 2 : 1;
  std::vector<double> v;
  v.reserve(part.rules() * a.size() * outputs);
  for (std::size_t i = 0; i < part.rules(); ++i) {
    for (std::size_t j = 0; j < a.size(); ++j) {
      v.push_back(a.steering(j));
      if (outputs == 2) v.push_back(a.speed(j, 0.0));
    }
  }
  return v;
}

}  // namespace

fuzzy_rl_controller::fuzzy_rl_controller(const rl_controller_params& p)
    : m_partition(*p.partition),
      m_actions(p.actions),
      m_fql(p.partition->rules(), p.actions->size(), p.actions->has_speed() ? 2 : 1,
            candidate_values(*p.partition, *p.actions), p.learner),
      m_mode(p.mode),
      m_speed_mps(p.speed_mps),
      m_firing(p.partition->rules(), 0.0),
      m_next_firing(p.partition->rules(), 0.0) {}

void fuzzy_rl_controller::reset(const sim::episode_context& ctx) {
  m_rng = gnp::rng::stream(ctx.seed, {ctx.episode_index, gnp::tag("controller")});
  m_cached = false;
}

sim::command fuzzy_rl_controller::act(const sim::observation& obs) {
  if (!m_cached || obs.step != m_cached_step) m_partition.firing(obs, m_firing);
  m_cached = false;
  const auto u =
      m_mode == rl_mode::learning ? m_fql.select(m_firing, m_rng) : m_fql.greedy(m_firing, m_rng);
  return sim::command::steer(u.size() > 1 ? u[1] : m_speed_mps, u[0]);
}

void fuzzy_rl_controller::learn(const sim::observation& next, double reward) {
  if (m_mode != rl_mode::learning) return;
  m_partition.firing(next, m_next_firing);
  const sim::step_events& ev = next.events;
  if (ev.episode_end && ev.ball_reached && !ev.ball_respawned)
    m_fql.update_terminal(reward);
  else
    m_fql.update(reward, m_next_firing);
  std::swap(m_firing, m_next_firing);
  m_cached = true;
  m_cached_step = next.step;
}

std::string fuzzy_rl_controller::describe_last_action() const {
  const auto phi = m_fql.firing();
  const auto chosen = m_fql.chosen();
  std::size_t best = phi.size();
  std::size_t firing = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    if (!(phi[i] > 0.0)) continue;
    ++firing;
    if (best == phi.size() || phi[i] > phi[best]) best = i;
  }
  if (best == phi.size() || best >= chosen.size()) return {};
  char strength[32];
  std::snprintf(strength, sizeof strength, "%.2f", phi[best]);
  return "rule " + m_partition.rule_name(best) + " (phi " + strength + ") chose " +
         m_actions->name(chosen[best]) + "; " + std::to_string(firing) +
         (firing == 1 ? " rule fires" : " rules fire");
}

void fuzzy_rl_controller::end_episode(const sim::observation&) {
  m_cached = false;
  if (m_mode == rl_mode::learning) m_fql.end_episode();
}

namespace {

void add(const char* id, const char* doc, const char* partition) {
  sim::controller_registry().add({id, doc, rl_controller_params::schema(partition),
                                  [](const nlohmann::json& p) -> sim::controller_ptr {
                                    return std::make_unique<fuzzy_rl_controller>(
                                        rl_controller_params::parse(p));
                                  }});
}

[[maybe_unused]] const bool registered = [] {
  add("fuzzy-rl",
      "Fuzzy-RL ball pursuit (fuzzy Q-learning over the ball angle partition); steering is the "
      "firing-weighted inferred action",
      "configs/fuzzy/rl-pursuit.fll");
  add("fuzzy-rl-avoid",
      "Fuzzy-RL wall avoidance (fuzzy Q-learning over the nearest wall's angle and distance)",
      "configs/fuzzy/rl-avoid.fll");
  add("fuzzy-rl-multi",
      "Fuzzy-RL pursuit with wall avoidance (fuzzy Q-learning over ball angle, wall angle and "
      "wall distance)",
      "configs/fuzzy/rl-multi.fll");
  return true;
}();

}  // namespace
}  // namespace gnp::control

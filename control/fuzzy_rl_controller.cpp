#include "control/fuzzy_rl_controller.hpp"

#include <cstdio>
#include <utility>

#include "core/error.hpp"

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

rl::fuzzy_q_learning make_learner(const rl_controller_params& p,
                                  fuzzy_rl_controller::consequents kind) {
  if (kind == fuzzy_rl_controller::consequents::per_output) {
    if (!p.actions->has_speed())
      throw input_error(
          "consequents",
          "per_output needs speed actions (an OutputVariable speed) in " + p.partition_file);
    return {p.partition->rules(), p.actions->steering_deg, p.learner};
  }
  return {p.partition->rules(), p.actions->size(), p.actions->has_speed() ? 2U : 1U,
          candidate_values(*p.partition, *p.actions), p.learner};
}

}  // namespace

fuzzy_rl_controller::fuzzy_rl_controller(const rl_controller_params& p, consequents kind)
    : learning_controller(p),
      m_fql(make_learner(p, kind)),
      m_firing(p.partition->rules(), 0.0),
      m_next_firing(p.partition->rules(), 0.0) {
  m_active.reserve(p.partition->rules());
  m_next_active.reserve(p.partition->rules());
  if (kind == consequents::per_output)
    m_speed.emplace(p.partition->rules(), p.actions->speed_mps, p.learner);
}

void fuzzy_rl_controller::encode_current(const sim::observation& obs) {
  m_partition.firing(obs, m_firing);
  m_active.assign(m_partition.active().begin(), m_partition.active().end());
}

sim::command fuzzy_rl_controller::choose(bool explore) {
  const auto u =
      explore ? m_fql.select(m_firing, m_active, m_rng) : m_fql.greedy(m_firing, m_active, m_rng);
  if (m_speed) {
    const auto v = explore ? m_speed->select(m_firing, m_active, m_rng)
                           : m_speed->greedy(m_firing, m_active, m_rng);
    return sim::command::steer(v[0], u[0]);
  }
  return sim::command::steer(u.size() > 1 ? u[1] : m_speed_mps, u[0]);
}

void fuzzy_rl_controller::update(const sim::observation& next, double reward, bool terminal) {
  m_partition.firing(next, m_next_firing);
  m_next_active.assign(m_partition.active().begin(), m_partition.active().end());
  if (terminal) {
    m_fql.update_terminal(reward);
    if (m_speed) m_speed->update_terminal(reward);
  } else {
    m_fql.update(reward, m_next_firing, m_next_active);
    if (m_speed) m_speed->update(reward, m_next_firing, m_next_active);
  }
  std::swap(m_firing, m_next_firing);
  std::swap(m_active, m_next_active);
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
  std::string action;
  if (m_speed) {
    const auto speed_chosen = m_speed->chosen();
    if (best >= speed_chosen.size()) return {};
    action = "steering " + m_actions->steering_names[chosen[best]] + ", speed " +
             m_actions->speed_names[speed_chosen[best]];
  } else {
    action = m_actions->name(chosen[best]);
  }
  return "rule " + m_partition.rule_name(best) + " (phi " + strength + ") chose " + action + "; " +
         std::to_string(firing) + (firing == 1 ? " rule fires" : " rules fire");
}

void fuzzy_rl_controller::end_learning_episode() {
  m_fql.end_episode();
  if (m_speed) m_speed->end_episode();
}

nlohmann::json fuzzy_rl_controller::to_json() const {
  if (!m_speed) return m_fql.save();
  return {{"steering", m_fql.save()}, {"speed", m_speed->save()}};
}

void fuzzy_rl_controller::from_json(const nlohmann::json& state) {
  if (!m_speed) {
    m_fql.load(state, "state");
    return;
  }
  if (!state.is_object() || !state.contains("steering") || !state.contains("speed"))
    throw input_error("state", "per-output consequents need the objects steering and speed");
  // Both or neither: load into copies so that a bad speed table leaves the steering one as it was.
  rl::fuzzy_q_learning steering = m_fql;
  rl::fuzzy_q_learning speed = *m_speed;
  steering.load(state.at("steering"), "state.steering");
  speed.load(state.at("speed"), "state.speed");
  m_fql = std::move(steering);
  m_speed = std::move(speed);
}

namespace {

void add_fuzzy_rl(const char* id, const char* doc, const char* partition) {
  gnp::schema s = rl_controller_params::schema(partition);
  s.string("consequents", "joint", {"joint", "per_output"},
           "with speed actions: joint (one candidate per steering x speed pair) or per_output "
           "(one steering and one speed consequent per rule)");
  sim::controller_registry().add(
      {id, doc, std::move(s), [](const nlohmann::json& p) -> sim::controller_ptr {
         return std::make_unique<fuzzy_rl_controller>(
             rl_controller_params::parse(p), p.at("consequents").get<std::string>() == "per_output"
                                                 ? fuzzy_rl_controller::consequents::per_output
                                                 : fuzzy_rl_controller::consequents::joint);
       }});
}

[[maybe_unused]] const bool fuzzy_rl_controller_registered = [] {
  add_fuzzy_rl(
      "fuzzy-rl",
      "Fuzzy-RL ball pursuit (fuzzy Q-learning over the ball angle partition); steering is the "
      "firing-weighted inferred action",
      "configs/fuzzy/rl-pursuit.fll");
  add_fuzzy_rl(
      "fuzzy-rl-avoid",
      "Fuzzy-RL wall avoidance (fuzzy Q-learning over the nearest wall's angle and distance)",
      "configs/fuzzy/rl-avoid.fll");
  add_fuzzy_rl(
      "fuzzy-rl-multi",
      "Fuzzy-RL pursuit with wall avoidance (fuzzy Q-learning over ball angle, wall angle and "
      "wall distance)",
      "configs/fuzzy/rl-multi.fll");
  return true;
}();

}  // namespace
}  // namespace gnp::control

#include "evo/gnp_program.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/error.hpp"

namespace gnp::evo {

gnp_program::gnp_program(const gnp_space& space, const gnp_genome& g)
    : gnp_program(space, g, space.rl()) {}

gnp_program::gnp_program(const gnp_space& space, const gnp_genome& g, const rl_options& rl)
    : m_exec(space.execution()), m_rl(rl) {
  space.validate(g);
  for (const auto& e : space.library())
    m_functions.push_back(e.prototype->clone());
  m_nodes.reserve(g.nodes.size());
  for (const auto& node : g.nodes) {
    c_node cn{static_cast<std::uint32_t>(m_subs.size()),
              static_cast<std::uint32_t>(node.subs.size()), node.time_delay, node.type};
    m_nodes.push_back(cn);
    for (const auto& sub : node.subs) {
      c_sub cs{};
      cs.first_connection = static_cast<std::uint32_t>(m_connections.size());
      cs.first_threshold = static_cast<std::uint32_t>(m_thresholds.size());
      cs.param = sub.param;
      m_connections.insert(m_connections.end(), sub.connections.begin(), sub.connections.end());
      if (node.type != node_type::start) {
        const library_entry* e = space.find(sub.function);
        cs.function = static_cast<std::uint32_t>(e - space.library().data());
        const auto t = m_functions[cs.function]->thresholds();
        cs.thresholds = static_cast<std::uint32_t>(t.size());
        for (std::size_t k = 0; k < t.size(); ++k) {
          double gap = std::numeric_limits<double>::infinity();
          if (k > 0) gap = std::min(gap, t[k] - t[k - 1]);
          if (k + 1 < t.size()) gap = std::min(gap, t[k + 1] - t[k]);
          if (!std::isfinite(gap)) gap = std::max(std::abs(t[k]), 1e-9);
          m_thresholds.push_back(t[k]);
          m_half_widths.push_back(0.5 * m_exec.fuzzy_width * gap);
        }
      }
      m_subs.push_back(cs);
      m_q.push_back(sub.q);
    }
  }
  m_td = rl::td_update(m_q.size(), m_rl.learner,
                       m_rl.learner.lambda > 0.0 ? rl::trace_rule::decaying : rl::trace_rule::none);
  const rl::policy& pi = m_rl.learner.policy;
  m_greedy = pi.kind() == rl::policy_kind::epsilon_greedy &&
             pi.schedule().kind() == rl::schedule_kind::constant && pi.parameter() == 0.0;
  m_node_visits.assign(m_nodes.size(), 0);
  m_sub_visits.assign(m_subs.size(), 0);
  m_current = m_connections[m_subs[0].first_connection];
}

gnp_program::gnp_program(const gnp_program& o)
    : sim::controller(o),
      m_exec(o.m_exec),
      m_rl(o.m_rl),
      m_nodes(o.m_nodes),
      m_subs(o.m_subs),
      m_connections(o.m_connections),
      m_thresholds(o.m_thresholds),
      m_half_widths(o.m_half_widths),
      m_q(o.m_q),
      m_td(o.m_td),
      m_greedy(o.m_greedy),
      m_node_visits(o.m_node_visits),
      m_sub_visits(o.m_sub_visits),
      m_guard_trips(o.m_guard_trips),
      m_rng(o.m_rng),
      m_stream_key(o.m_stream_key),
      m_current(o.m_current),
      m_prev_sub(o.m_prev_sub),
      m_pending_reward(o.m_pending_reward),
      m_command(o.m_command) {
  for (const auto& f : o.m_functions)
    m_functions.push_back(f->clone());
  m_learning_functions = o.m_learning_functions;
}

void gnp_program::reset(const sim::episode_context& ctx) {
  m_rng = rng::stream(ctx.seed, {ctx.episode_index, m_stream_key, tag("gnp")});
  m_current = m_connections[m_subs[0].first_connection];
  m_prev_sub = npos;
  m_pending_reward = 0.0;
  m_td.clear();
  m_command = sim::command::stop();
  ++m_node_visits[0];
  ++m_sub_visits[0];
  m_learning_functions.clear();
  for (std::uint32_t i = 0; i < m_functions.size(); ++i) {
    m_functions[i]->reset(ctx);
    if (m_functions[i]->learns()) m_learning_functions.push_back(i);
  }
}

void gnp_program::learn(const sim::observation& next, double reward) {
  if (m_rl.learning) m_pending_reward += reward;
  for (const std::uint32_t i : m_learning_functions)
    m_functions[i]->learn(next, reward);
}

void gnp_program::end_episode(const sim::observation& last) {
  if (m_rl.learning) m_rl.learner.policy.end_episode();
  for (auto& f : m_functions)
    f->end_episode(last);
}

std::uint32_t gnp_program::choose(const c_node& n) noexcept {
  if (n.sub_count == 1) return n.first_sub;
  const std::span<const double> q(m_q.data() + n.first_sub, n.sub_count);
  const std::size_t a =
      m_greedy ? rl::greedy_action(q, m_rng) : m_rl.learner.policy.select(q, m_rng);
  return n.first_sub + static_cast<std::uint32_t>(a);
}

std::uint32_t gnp_program::branch(const c_sub& s, const sim::observation& obs) noexcept {
  const double x = m_functions[s.function]->measure(obs);
  const double* t = m_thresholds.data() + s.first_threshold;
  std::uint32_t b = 0;
  while (b < s.thresholds && x >= t[b])
    ++b;
  if (!m_exec.fuzzy_judgments) return b;
  const double* h = m_half_widths.data() + s.first_threshold;
  // Only the thresholds on either side of x can have a ramp that holds x.
  for (std::uint32_t k = b > 0 ? b - 1 : 0; k < s.thresholds && k <= b; ++k) {
    if (x > t[k] - h[k] && x < t[k] + h[k]) {
      const double upper = (x - (t[k] - h[k])) / (2.0 * h[k]);
      return m_rng.uniform() < upper ? k + 1 : k;
    }
  }
  return b;
}

void gnp_program::sarsa(std::uint32_t next_sub) noexcept {
  if (m_prev_sub != npos) m_td.step(m_q, m_prev_sub, m_pending_reward, m_q[next_sub], m_rl.learner);
  m_prev_sub = next_sub;
  m_pending_reward = 0.0;
}

// One loop for both entry points; the unobserved instantiation compiles to the same code as a
// loop that never heard of observers (checked with callgrind on gnp_bench_gnp).
template <bool observed>
sim::command gnp_program::run_step(const sim::observation& obs, node_observer* observer) {
  std::uint32_t spent = 0;
  for (std::uint32_t executed = 0;; ++executed) {
    if (executed >= m_exec.max_nodes_per_step) {
      ++m_guard_trips;
      break;
    }
    const c_node& n = m_nodes[m_current];
    const std::uint32_t s = choose(n);
    ++m_node_visits[m_current];
    ++m_sub_visits[s];
    if constexpr (observed) observer->on_node(m_current, s - n.first_sub);
    if (m_rl.learning) sarsa(s);
    const c_sub& sub = m_subs[s];
    if (n.type == node_type::judgment) {
      m_current = m_connections[sub.first_connection + branch(sub, obs)];
    } else {
      m_functions[sub.function]->process(obs, sub.param, m_command);
      m_current = m_connections[sub.first_connection];
    }
    spent += n.time;
    if (spent >= m_exec.step_budget) break;
  }
  return m_command;
}

sim::command gnp_program::act(const sim::observation& obs) {
  return run_step<false>(obs, nullptr);
}

sim::command gnp_program::act_observed(const sim::observation& obs, node_observer& observer) {
  return run_step<true>(obs, &observer);
}

nlohmann::json gnp_program::to_json() const {
  return {{"q", m_q}};
}

void gnp_program::from_json(const nlohmann::json& state) {
  if (!state.is_object() || !state.contains("q") || !state.at("q").is_array())
    throw input_error("q", "must be an array of Q-values");
  const auto& q = state.at("q");
  if (q.size() != m_q.size())
    throw input_error("q", "expected " + std::to_string(m_q.size()) + " Q-values, got " +
                               std::to_string(q.size()));
  std::vector<double> values(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!q[i].is_number()) throw input_error(join_path("q", i), "must be a number");
    values[i] = q[i].get<double>();
  }
  m_q = std::move(values);
}

void gnp_program::write_back(gnp_genome& g) const {
  std::size_t k = 0;
  for (auto& node : g.nodes)
    for (auto& sub : node.subs)
      sub.q = m_q.at(k++);
}

void gnp_program::clear_counters() noexcept {
  std::fill(m_node_visits.begin(), m_node_visits.end(), 0);
  std::fill(m_sub_visits.begin(), m_sub_visits.end(), 0);
  m_guard_trips = 0;
}

}  // namespace gnp::evo

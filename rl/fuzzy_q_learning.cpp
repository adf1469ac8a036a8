#include "rl/fuzzy_q_learning.hpp"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "rl/policy.hpp"

namespace gnp::rl {

using nlohmann::json;

fuzzy_q_table fuzzy_q_table::parse(const json& j, const std::string& path) {
  detail::expect_header(j, path, "gnp.fuzzy_q_table");
  const std::size_t rules = detail::read_count(j, path, "rules");
  const std::size_t actions = detail::read_count(j, path, "actions");
  const std::size_t outputs = detail::read_count(j, path, "outputs");
  fuzzy_q_table t;
  t.q = q_table(rules, actions);
  t.outputs = outputs;
  t.action_values.assign(rules * actions * outputs, 0.0);

  const auto q = j.find("q");
  const std::string q_path = join_path(path, "q");
  if (q == j.end()) throw input_error(q_path, "missing");
  detail::read_array(*q, q_path, rules);
  for (std::size_t i = 0; i < rules; ++i) {
    const std::string row_path = join_path(q_path, i);
    const json& row = detail::read_array((*q)[i], row_path, actions);
    for (std::size_t a = 0; a < actions; ++a)
      t.q(i, a) = detail::read_number(row[a], join_path(row_path, a));
  }

  const auto av = j.find("action_values");
  const std::string av_path = join_path(path, "action_values");
  if (av == j.end()) throw input_error(av_path, "missing");
  detail::read_array(*av, av_path, rules);
  for (std::size_t i = 0; i < rules; ++i) {
    const std::string row_path = join_path(av_path, i);
    const json& row = detail::read_array((*av)[i], row_path, actions);
    for (std::size_t a = 0; a < actions; ++a) {
      const std::string cell_path = join_path(row_path, a);
      double* out = t.action_values.data() + (i * actions + a) * outputs;
      if (outputs == 1 && !row[a].is_array()) {
        out[0] = detail::read_number(row[a], cell_path);
        continue;
      }
      const json& cell = detail::read_array(row[a], cell_path, outputs);
      for (std::size_t d = 0; d < outputs; ++d)
        out[d] = detail::read_number(cell[d], join_path(cell_path, d));
    }
  }
  return t;
}

void to_json(json& j, const fuzzy_q_table& t) {
  json q = json::array();
  json av = json::array();
  for (std::size_t i = 0; i < t.rules(); ++i) {
    const auto r = t.q.row(i);
    q.push_back(json(std::vector<double>(r.begin(), r.end())));
    json row = json::array();
    for (std::size_t a = 0; a < t.actions(); ++a) {
      const double* v = t.action(i, a);
      if (t.outputs == 1)
        row.push_back(v[0]);
      else
        row.push_back(json(std::vector<double>(v, v + t.outputs)));
    }
    av.push_back(std::move(row));
  }
  j = json{{"format", "gnp.fuzzy_q_table"}, {"version", 1},         {"rules", t.rules()},
           {"actions", t.actions()},        {"outputs", t.outputs}, {"q", std::move(q)},
           {"action_values", std::move(av)}};
}

void from_json(const json& j, fuzzy_q_table& t) {
  t = fuzzy_q_table::parse(j);
}

static std::vector<double> replicate(std::size_t rules, const std::vector<double>& candidates) {
  std::vector<double> v;
  v.reserve(rules * candidates.size());
  for (std::size_t i = 0; i < rules; ++i)
    v.insert(v.end(), candidates.begin(), candidates.end());
  return v;
}

fuzzy_q_learning::fuzzy_q_learning(std::size_t rules, const std::vector<double>& candidates,
                                   const learner_params& params)
    : fuzzy_q_learning(rules, candidates.size(), 1, replicate(rules, candidates), params) {}

fuzzy_q_learning::fuzzy_q_learning(std::size_t rules, std::size_t actions, std::size_t outputs,
                                   std::vector<double> action_values, const learner_params& params)
    : m_params(params) {
  params.validate();
  if (rules == 0 || actions == 0 || outputs == 0)
    throw std::invalid_argument("fuzzy_q_learning: rules, actions and outputs must be > 0");
  if (action_values.size() != rules * actions * outputs)
    throw std::invalid_argument(
        "fuzzy_q_learning: action_values must hold rules x actions x "
        "outputs values");
  m_table.q = q_table(rules, actions, params.initial_q);
  m_table.outputs = outputs;
  m_table.action_values = std::move(action_values);
  m_e = eligibility_traces(rules * actions, params.traces, params.trace_cutoff);
  m_phi.assign(rules, 0.0);
  m_next_phi.assign(rules, 0.0);
  m_chosen.assign(rules, 0);
  m_active.reserve(rules);
  m_next_active.reserve(rules);
  m_scan.reserve(rules);
  m_action.assign(outputs, 0.0);
}

void fuzzy_q_learning::scan(std::span<const double> firing) {
  if (firing.size() != m_phi.size())
    throw std::invalid_argument("fuzzy_q_learning: expected " + std::to_string(m_phi.size()) +
                                " firing strengths, got " + std::to_string(firing.size()));
  m_scan.clear();
  for (std::size_t i = 0; i < firing.size(); ++i) {
    const double w = firing[i];
    if (!(w >= 0) || !std::isfinite(w))
      throw std::invalid_argument("fuzzy_q_learning: firing strengths must be finite and >= 0");
    if (w > 0) m_scan.push_back(i);
  }
}

void fuzzy_q_learning::normalise(std::span<const double> firing,
                                 std::span<const std::size_t> active, std::vector<double>& out,
                                 std::vector<std::size_t>& out_active) const {
  if (firing.size() != out.size())
    throw std::invalid_argument("fuzzy_q_learning: expected " + std::to_string(out.size()) +
                                " firing strengths, got " + std::to_string(firing.size()));
  // Summing the positive entries in ascending order gives the bits of summing all of them.
  double sum = 0;
  for (const std::size_t i : active) {
    const double w = firing[i];
    if (!(w >= 0) || !std::isfinite(w))
      throw std::invalid_argument("fuzzy_q_learning: firing strengths must be finite and >= 0");
    sum += w;
  }
  if (sum <= 0) throw std::invalid_argument("fuzzy_q_learning: no rule fires");
  for (const std::size_t i : out_active)
    out[i] = 0.0;
  out_active.assign(active.begin(), active.end());
  for (const std::size_t i : active)
    out[i] = firing[i] / sum;
}

void fuzzy_q_learning::infer(rng& r, bool explore) {
  const std::size_t outputs = m_table.outputs;
  std::fill(m_action.begin(), m_action.end(), 0.0);
  double q = 0;
  for (const std::size_t i : m_active) {
    const double phi = m_phi[i];
    const auto row = m_table.q.row(i);
    const std::size_t j = explore ? m_params.policy.choose(row, r) : greedy_action(row, r);
    m_chosen[i] = j;
    const double* a = m_table.action(i, j);
    for (std::size_t d = 0; d < outputs; ++d)
      m_action[d] += phi * a[d];
    q += phi * row[j];
  }
  m_q_value = q;
}

std::span<const double> fuzzy_q_learning::select(std::span<const double> firing, rng& r) {
  scan(firing);
  return select(firing, m_scan, r);
}

std::span<const double> fuzzy_q_learning::greedy(std::span<const double> firing, rng& r) {
  scan(firing);
  return greedy(firing, m_scan, r);
}

std::span<const double> fuzzy_q_learning::select(std::span<const double> firing,
                                                 std::span<const std::size_t> active, rng& r) {
  normalise(firing, active, m_phi, m_active);
  infer(r, true);
  m_params.policy.count_step();
  m_pending = true;
  return m_action;
}

std::span<const double> fuzzy_q_learning::greedy(std::span<const double> firing,
                                                 std::span<const std::size_t> active, rng& r) {
  normalise(firing, active, m_phi, m_active);
  infer(r, false);
  m_pending = false;
  return m_action;
}

double fuzzy_q_learning::value(std::span<const double> firing) {
  scan(firing);
  return value(firing, m_scan);
}

double fuzzy_q_learning::value(std::span<const double> firing,
                               std::span<const std::size_t> active) {
  normalise(firing, active, m_next_phi, m_next_active);
  double v = 0;
  for (const std::size_t i : m_next_active)
    v += m_next_phi[i] * m_table.q.max(i);
  return v;
}

void fuzzy_q_learning::learn(double delta) noexcept {
  m_delta = delta;
  for (const std::size_t i : m_active)
    m_e.visit(m_table.q.index(i, m_chosen[i]), m_phi[i]);
}

void fuzzy_q_learning::update(double reward, std::span<const double> next_firing) {
  scan(next_firing);
  update(reward, next_firing, m_scan);
}

void fuzzy_q_learning::update(double reward, std::span<const double> next_firing,
                              std::span<const std::size_t> next_active) {
  if (!m_pending) throw std::logic_error("fuzzy_q_learning: update without a select");
  const double v = value(next_firing, next_active);
  learn(reward + m_params.gamma * v - m_q_value);
  m_e.apply(m_table.q.values(), m_params.alpha * m_delta, m_params.gamma * m_params.lambda);
  m_pending = false;
}

void fuzzy_q_learning::update_terminal(double reward) noexcept {
  if (!m_pending) return;
  learn(reward - m_q_value);
  m_e.add_to(m_table.q.values(), m_params.alpha * m_delta);
  m_e.clear();
  m_pending = false;
}

void fuzzy_q_learning::end_episode() noexcept {
  m_e.clear();
  m_pending = false;
  m_params.policy.end_episode();
}

json fuzzy_q_learning::save() const {
  return json{{"params", m_params}, {"table", m_table}};
}

void fuzzy_q_learning::load(const json& j, const std::string& path) {
  if (!j.is_object()) throw input_error(path, "must be an object");
  const auto p = j.find("params");
  if (p == j.end()) throw input_error(join_path(path, "params"), "missing");
  const auto t = j.find("table");
  if (t == j.end()) throw input_error(join_path(path, "table"), "missing");
  learner_params params = learner_params::parse(*p, join_path(path, "params"));
  fuzzy_q_table table = fuzzy_q_table::parse(*t, join_path(path, "table"));
  const std::string tp = join_path(path, "table");
  auto check = [&](const char* key, std::size_t want, std::size_t got) {
    if (want != got)
      throw input_error(join_path(tp, key),
                        "expected " + std::to_string(want) + ", got " + std::to_string(got));
  };
  check("rules", rules(), table.rules());
  check("actions", actions(), table.actions());
  check("outputs", outputs(), table.outputs);
  m_params = std::move(params);
  m_table = std::move(table);
  m_e = eligibility_traces(m_table.q.size(), m_params.traces, m_params.trace_cutoff);
  m_pending = false;
}

}  // namespace gnp::rl

#include "rl/policy.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {

using nlohmann::json;

std::size_t greedy_action(std::span<const double> q, rng& r) noexcept {
  // Two passes so a tie costs exactly one draw and no tie costs none.
  double best = q[0];
  std::size_t ties = 1;
  std::size_t first = 0;
  for (std::size_t a = 1; a < q.size(); ++a) {
    if (q[a] > best) {
      best = q[a];
      ties = 1;
      first = a;
    } else if (q[a] == best) {
      ++ties;
    }
  }
  if (ties == 1) return first;
  std::uint64_t pick = r.below(ties);
  for (std::size_t a = first;; ++a) {
    if (q[a] == best && pick-- == 0) return a;
  }
}

bool is_greedy(std::span<const double> q, std::size_t a) noexcept {
  return q[a] == *std::max_element(q.begin(), q.end());
}

std::size_t epsilon_greedy_action(std::span<const double> q, double epsilon, rng& r) noexcept {
  if (r.uniform() < epsilon) return static_cast<std::size_t>(r.below(q.size()));
  return greedy_action(q, r);
}

void epsilon_greedy_probabilities(std::span<const double> q, double epsilon,
                                  std::span<double> out) noexcept {
  const double best = *std::max_element(q.begin(), q.end());
  const auto ties = static_cast<double>(std::count(q.begin(), q.end(), best));
  const double base = epsilon / static_cast<double>(q.size());
  for (std::size_t a = 0; a < q.size(); ++a)
    out[a] = base + (q[a] == best ? (1.0 - epsilon) / ties : 0.0);
}

double epsilon_greedy_expectation(std::span<const double> q, double epsilon) noexcept {
  double sum = 0;
  double best = q[0];
  for (const double v : q) {
    sum += v;
    best = std::max(best, v);
  }
  return epsilon * (sum / static_cast<double>(q.size())) + (1.0 - epsilon) * best;
}

std::size_t softmax_action(std::span<const double> q, double temperature, rng& r) noexcept {
  if (temperature <= 0) return greedy_action(q, r);
  const double best = *std::max_element(q.begin(), q.end());
  double sum = 0;
  for (const double v : q)
    sum += std::exp((v - best) / temperature);
  // Walking the same exponentials again avoids a scratch buffer; they are recomputed bit for
  // bit, so the cumulative sum reaches `sum` exactly.
  const double u = r.uniform() * sum;
  double acc = 0;
  for (std::size_t a = 0; a + 1 < q.size(); ++a) {
    acc += std::exp((q[a] - best) / temperature);
    if (u < acc) return a;
  }
  return q.size() - 1;
}

void softmax_probabilities(std::span<const double> q, double temperature,
                           std::span<double> out) noexcept {
  if (temperature <= 0) {
    epsilon_greedy_probabilities(q, 0.0, out);
    return;
  }
  const double best = *std::max_element(q.begin(), q.end());
  double sum = 0;
  for (std::size_t a = 0; a < q.size(); ++a) {
    out[a] = std::exp((q[a] - best) / temperature);
    sum += out[a];
  }
  for (std::size_t a = 0; a < q.size(); ++a)
    out[a] /= sum;
}

double softmax_expectation(std::span<const double> q, double temperature) noexcept {
  if (temperature <= 0) return *std::max_element(q.begin(), q.end());
  const double best = *std::max_element(q.begin(), q.end());
  double sum = 0;
  double weighted = 0;
  for (const double v : q) {
    const double w = std::exp((v - best) / temperature);
    sum += w;
    weighted += w * v;
  }
  return weighted / sum;
}

std::string to_string(policy_kind k) {
  return k == policy_kind::epsilon_greedy ? "epsilon_greedy" : "softmax";
}

std::string to_string(decay_unit u) {
  return u == decay_unit::step ? "step" : "episode";
}

policy::policy(policy_kind kind, epsilon_schedule schedule, decay_unit unit)
    : m_kind(kind), m_schedule(schedule), m_unit(unit) {
  refresh();
}

void policy::probabilities(std::span<const double> q, std::span<double> out) const noexcept {
  if (m_kind == policy_kind::epsilon_greedy)
    epsilon_greedy_probabilities(q, m_param, out);
  else
    softmax_probabilities(q, m_param, out);
}

void policy::set_counters(std::uint64_t steps, std::uint64_t episodes) noexcept {
  m_steps = steps;
  m_episodes = episodes;
  refresh();
}

policy policy::parse(const json& j, const std::string& path) {
  if (!j.is_object()) throw input_error(path, "must be an object, got " + j.dump());
  for (const auto& [key, value] : j.items()) {
    if (key != "kind" && key != "schedule" && key != "decay_per" && key != "steps" &&
        key != "episodes")
      throw input_error(join_path(path, key), "unknown key");
  }
  auto string_field = [&](const char* key, const char* def) {
    const auto it = j.find(key);
    if (it == j.end()) return std::string(def);
    if (!it->is_string())
      throw input_error(join_path(path, key), "must be a string, got " + it->dump());
    return it->get<std::string>();
  };
  auto counter = [&](const char* key) -> std::uint64_t {
    const auto it = j.find(key);
    if (it == j.end()) return 0;
    if (!it->is_number_unsigned())
      throw input_error(join_path(path, key), "must be an integer >= 0, got " + it->dump());
    return it->get<std::uint64_t>();
  };
  const std::string kind = string_field("kind", "epsilon_greedy");
  policy_kind k;
  if (kind == "epsilon_greedy")
    k = policy_kind::epsilon_greedy;
  else if (kind == "softmax")
    k = policy_kind::softmax;
  else
    throw input_error(join_path(path, "kind"),
                      "must be epsilon_greedy or softmax, got \"" + kind + "\"");
  const std::string unit = string_field("decay_per", "episode");
  decay_unit u;
  if (unit == "step")
    u = decay_unit::step;
  else if (unit == "episode")
    u = decay_unit::episode;
  else
    throw input_error(join_path(path, "decay_per"),
                      "must be step or episode, got \"" + unit + "\"");
  epsilon_schedule s;
  if (const auto it = j.find("schedule"); it != j.end())
    s = epsilon_schedule::parse(*it, join_path(path, "schedule"));
  if (k == policy_kind::epsilon_greedy && (s.start() > 1 || s.end() > 1))
    throw input_error(join_path(path, "schedule"), "epsilon must be in [0, 1]");
  policy p(k, s, u);
  p.set_counters(counter("steps"), counter("episodes"));
  return p;
}

void to_json(json& j, const policy& p) {
  j = json{{"kind", to_string(p.kind())},
           {"schedule", p.schedule()},
           {"decay_per", to_string(p.unit())},
           {"steps", p.steps()},
           {"episodes", p.episodes()}};
}

void from_json(const json& j, policy& p) {
  p = policy::parse(j);
}

}  // namespace gnp::rl

#include "rl/epsilon_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {

using nlohmann::json;

std::string to_string(schedule_kind k) {
  switch (k) {
    case schedule_kind::constant:
      return "constant";
    case schedule_kind::linear:
      return "linear";
    case schedule_kind::exponential:
      return "exponential";
  }
  return "constant";
}

static void check_value(double v, const char* what) {
  if (!std::isfinite(v) || v < 0)
    throw std::invalid_argument(std::string("epsilon_schedule: ") + what +
                                " must be finite and >= 0");
}

epsilon_schedule epsilon_schedule::constant(double value) {
  check_value(value, "value");
  epsilon_schedule s;
  s.m_kind = schedule_kind::constant;
  s.m_start = s.m_end = value;
  return s;
}

epsilon_schedule epsilon_schedule::linear(double start, double end, std::uint64_t steps) {
  check_value(start, "start");
  check_value(end, "end");
  if (steps == 0) throw std::invalid_argument("epsilon_schedule: steps must be > 0");
  epsilon_schedule s;
  s.m_kind = schedule_kind::linear;
  s.m_start = start;
  s.m_end = end;
  s.m_steps = steps;
  return s;
}

epsilon_schedule epsilon_schedule::exponential(double start, double end, double rate) {
  check_value(start, "start");
  check_value(end, "end");
  if (!(rate > 0 && rate <= 1))
    throw std::invalid_argument("epsilon_schedule: rate must be in (0, 1]");
  if (end > start) throw std::invalid_argument("epsilon_schedule: end must be <= start");
  epsilon_schedule s;
  s.m_kind = schedule_kind::exponential;
  s.m_start = start;
  s.m_end = end;
  s.m_rate = rate;
  return s;
}

double epsilon_schedule::value(std::uint64_t t) const noexcept {
  switch (m_kind) {
    case schedule_kind::constant:
      return m_start;
    case schedule_kind::linear: {
      if (t >= m_steps) return m_end;
      return m_start + (m_end - m_start) * (static_cast<double>(t) / static_cast<double>(m_steps));
    }
    case schedule_kind::exponential:
      return std::max(m_end, m_start * std::pow(m_rate, static_cast<double>(t)));
  }
  return m_start;
}

epsilon_schedule epsilon_schedule::parse(const json& j, const std::string& path) {
  if (!j.is_object()) throw input_error(path, "must be an object, got " + j.dump());
  static const char* const known[] = {"kind", "start", "end", "steps", "rate"};
  // Named, not a structured binding: clang before 16 cannot capture a binding in a lambda.
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return key == k; }) ==
        std::end(known))
      throw input_error(join_path(path, key), "unknown key");
  }
  auto number = [&](const char* key, double def) {
    const auto it = j.find(key);
    if (it == j.end()) return def;
    if (!it->is_number())
      throw input_error(join_path(path, key), "must be a number, got " + it->dump());
    const double v = it->get<double>();
    if (!std::isfinite(v) || v < 0)
      throw input_error(join_path(path, key), "must be >= 0, got " + it->dump());
    return v;
  };
  std::string kind = "constant";
  if (const auto it = j.find("kind"); it != j.end()) {
    if (!it->is_string())
      throw input_error(join_path(path, "kind"), "must be a string, got " + it->dump());
    kind = it->get<std::string>();
  }
  const double start = number("start", 0.1);
  if (kind == "constant") return constant(start);
  const double end = number("end", 0.0);
  if (kind == "linear") {
    long long steps = 1;
    if (const auto it = j.find("steps"); it != j.end()) {
      if (!it->is_number_integer() || it->get<long long>() <= 0)
        throw input_error(join_path(path, "steps"), "must be an integer > 0, got " + it->dump());
      steps = it->get<long long>();
    } else {
      throw input_error(join_path(path, "steps"), "missing (required for a linear schedule)");
    }
    return linear(start, end, static_cast<std::uint64_t>(steps));
  }
  if (kind == "exponential") {
    const double rate = number("rate", 1.0);
    if (!(rate > 0 && rate <= 1))
      throw input_error(join_path(path, "rate"), "must be in (0, 1], got " + std::to_string(rate));
    if (end > start)
      throw input_error(join_path(path, "end"), "must be <= start for an exponential schedule");
    return exponential(start, end, rate);
  }
  throw input_error(join_path(path, "kind"),
                    "must be one of constant, linear, exponential, got \"" + kind + "\"");
}

void to_json(json& j, const epsilon_schedule& s) {
  j = json{{"kind", to_string(s.kind())}, {"start", s.start()}};
  if (s.kind() == schedule_kind::linear) {
    j["end"] = s.end();
    j["steps"] = s.steps();
  } else if (s.kind() == schedule_kind::exponential) {
    j["end"] = s.end();
    j["rate"] = s.rate();
  }
}

void from_json(const json& j, epsilon_schedule& s) {
  s = epsilon_schedule::parse(j);
}

}  // namespace gnp::rl

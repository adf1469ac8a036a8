#pragma once
// A decay schedule for an exploration parameter: epsilon of epsilon-greedy or the temperature of
// softmax, as a function of a counter t (steps or episodes; the owner decides which).
//
//   constant:     value(t) = start
//   linear:       value(t) = start + (end - start) * min(t, steps) / steps
//   exponential:  value(t) = max(end, start * rate^t)        (end <= start; rate in (0, 1])
//
// JSON: {"kind": "constant"|"linear"|"exponential", "start": 0.1, "end": 0.01, "steps": 1000,
//        "rate": 0.999}; missing keys take the defaults below, unknown keys are refused.

#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace gnp::rl {

enum class schedule_kind { constant, linear, exponential };

std::string to_string(schedule_kind k);

class epsilon_schedule {
 public:
  /// Constant 0.1, the textbook's default.
  epsilon_schedule() = default;
  static epsilon_schedule constant(double value);
  /// From `start` to `end` in `steps` (> 0) equal decrements, then `end`.
  static epsilon_schedule linear(double start, double end, std::uint64_t steps);
  /// `start * rate^t`, floored at `end`.
  static epsilon_schedule exponential(double start, double end, double rate);

  double value(std::uint64_t t) const noexcept;

  schedule_kind kind() const noexcept { return m_kind; }
  double start() const noexcept { return m_start; }
  double end() const noexcept { return m_end; }
  std::uint64_t steps() const noexcept { return m_steps; }
  double rate() const noexcept { return m_rate; }

  /// Throws gnp::input_error naming `path.key` for a bad kind, type or value (values must be
  /// finite and >= 0; `steps` > 0 for linear; `rate` in (0, 1] and `end` <= `start` for
  /// exponential).
  static epsilon_schedule parse(const nlohmann::json& j, const std::string& path = "");

  friend bool operator==(const epsilon_schedule&, const epsilon_schedule&) = default;

 private:
  schedule_kind m_kind = schedule_kind::constant;
  double m_start = 0.1;
  double m_end = 0.1;
  std::uint64_t m_steps = 1;
  double m_rate = 1.0;
};

void to_json(nlohmann::json& j, const epsilon_schedule& s);
void from_json(const nlohmann::json& j, epsilon_schedule& s);

}  // namespace gnp::rl

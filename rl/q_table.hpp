#pragma once
// Tabular action values Q(s, a) and state values V(s).
//
// A q_table holds `states x actions` doubles, state-major, so the values of one state's actions
// are contiguous and `row(s)` is a span a policy reads without copying. A value_table holds one
// double per state. Both are plain value types: copy them to snapshot a learner.
//
// JSON (nlohmann, ADL to_json/from_json):
//
//   {"format": "gnp.q_table", "version": 1, "states": 2, "actions": 3,
//    "values": [[0, 0.5, -1], [1, 2, 3]]}
//   {"format": "gnp.value_table", "version": 1, "states": 3, "values": [0.1, 0.2, 0.3]}
//
// `from_json` validates everything and throws gnp::input_error naming the field
// (`values[1]: expected 3 numbers, got 2`); use input_error::nested to prefix an outer path.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace gnp::rl {

class q_table {
 public:
  q_table() = default;
  /// `states x actions` values, all `initial`. Throws std::invalid_argument when either count is
  /// zero.
  q_table(std::size_t states, std::size_t actions, double initial = 0.0);

  std::size_t states() const noexcept { return m_states; }
  std::size_t actions() const noexcept { return m_actions; }
  std::size_t size() const noexcept { return m_values.size(); }

  double& operator()(std::size_t s, std::size_t a) noexcept { return m_values[s * m_actions + a]; }
  double operator()(std::size_t s, std::size_t a) const noexcept {
    return m_values[s * m_actions + a];
  }
  /// The flat index of (s, a), the index eligibility traces use.
  std::size_t index(std::size_t s, std::size_t a) const noexcept { return s * m_actions + a; }

  std::span<double> row(std::size_t s) noexcept {
    return {m_values.data() + s * m_actions, m_actions};
  }
  std::span<const double> row(std::size_t s) const noexcept {
    return {m_values.data() + s * m_actions, m_actions};
  }
  /// max_a Q(s, a).
  double max(std::size_t s) const noexcept;

  std::vector<double>& values() noexcept { return m_values; }
  const std::vector<double>& values() const noexcept { return m_values; }
  void fill(double v) noexcept;

  /// Throws gnp::input_error naming the field (prefixed by `path`) for a wrong format, version,
  /// shape or type.
  static q_table parse(const nlohmann::json& j, const std::string& path = "");

  friend bool operator==(const q_table&, const q_table&) = default;

 private:
  std::size_t m_states = 0;
  std::size_t m_actions = 0;
  std::vector<double> m_values;
};

class value_table {
 public:
  value_table() = default;
  /// `states` values, all `initial`. Throws std::invalid_argument when `states` is zero.
  explicit value_table(std::size_t states, double initial = 0.0);

  std::size_t states() const noexcept { return m_values.size(); }
  double& operator[](std::size_t s) noexcept { return m_values[s]; }
  double operator[](std::size_t s) const noexcept { return m_values[s]; }
  std::vector<double>& values() noexcept { return m_values; }
  const std::vector<double>& values() const noexcept { return m_values; }
  void fill(double v) noexcept;

  /// Throws gnp::input_error naming the field (prefixed by `path`).
  static value_table parse(const nlohmann::json& j, const std::string& path = "");

  friend bool operator==(const value_table&, const value_table&) = default;

 private:
  std::vector<double> m_values;
};

void to_json(nlohmann::json& j, const q_table& t);
void from_json(const nlohmann::json& j, q_table& t);
void to_json(nlohmann::json& j, const value_table& t);
void from_json(const nlohmann::json& j, value_table& t);

namespace detail {
// Shared JSON validation helpers for the rl tables.
void expect_header(const nlohmann::json& j, const std::string& path, const char* format);
std::size_t read_count(const nlohmann::json& j, const std::string& path, const char* key);
const nlohmann::json& read_array(const nlohmann::json& j, const std::string& path, std::size_t n);
double read_number(const nlohmann::json& j, const std::string& path);
}  // namespace detail

}  // namespace gnp::rl

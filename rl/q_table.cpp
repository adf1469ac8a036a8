#include "rl/q_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::rl {

using nlohmann::json;

q_table::q_table(std::size_t states, std::size_t actions, double initial)
    : m_states(states), m_actions(actions) {
  if (states == 0 || actions == 0)
    throw std::invalid_argument("q_table: states and actions must be > 0");
  m_values.assign(states * actions, initial);
}

double q_table::max(std::size_t s) const noexcept {
  const auto r = row(s);
  return *std::max_element(r.begin(), r.end());
}

void q_table::fill(double v) noexcept {
  std::fill(m_values.begin(), m_values.end(), v);
}

value_table::value_table(std::size_t states, double initial) {
  if (states == 0) throw std::invalid_argument("value_table: states must be > 0");
  m_values.assign(states, initial);
}

void value_table::fill(double v) noexcept {
  std::fill(m_values.begin(), m_values.end(), v);
}

namespace detail {

void expect_header(const json& j, const std::string& path, const char* format) {
  if (!j.is_object()) throw input_error(path, "must be an object");
  const auto f = j.find("format");
  if (f == j.end()) throw input_error(join_path(path, "format"), "missing");
  if (!f->is_string() || f->get<std::string>() != format)
    throw input_error(join_path(path, "format"),
                      std::string("must be \"") + format + "\", got " + f->dump());
  const auto v = j.find("version");
  if (v == j.end()) throw input_error(join_path(path, "version"), "missing");
  if (!v->is_number_integer() || v->get<long long>() != 1)
    throw input_error(join_path(path, "version"), "must be 1, got " + v->dump());
}

std::size_t read_count(const json& j, const std::string& path, const char* key) {
  const auto it = j.find(key);
  const std::string where = join_path(path, key);
  if (it == j.end()) throw input_error(where, "missing");
  if (!it->is_number_integer() || it->get<long long>() <= 0)
    throw input_error(where, "must be an integer > 0, got " + it->dump());
  return static_cast<std::size_t>(it->get<long long>());
}

const json& read_array(const json& j, const std::string& path, std::size_t n) {
  if (!j.is_array()) throw input_error(path, "must be an array, got " + std::string(j.type_name()));
  if (j.size() != n)
    throw input_error(
        path, "expected " + std::to_string(n) + " entries, got " + std::to_string(j.size()));
  return j;
}

double read_number(const json& j, const std::string& path) {
  if (!j.is_number()) throw input_error(path, "must be a number, got " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw input_error(path, "must be finite, got " + j.dump());
  return v;
}

}  // namespace detail

q_table q_table::parse(const json& j, const std::string& path) {
  detail::expect_header(j, path, "gnp.q_table");
  const std::size_t states = detail::read_count(j, path, "states");
  const std::size_t actions = detail::read_count(j, path, "actions");
  const auto it = j.find("values");
  const std::string where = join_path(path, "values");
  if (it == j.end()) throw input_error(where, "missing");
  detail::read_array(*it, where, states);
  // Every row's length is checked before the table is allocated: the sizes a file claims are
  // then bounded by what the file holds (a claim of 10^9 actions would otherwise allocate first).
  for (std::size_t s = 0; s < states; ++s)
    detail::read_array((*it)[s], join_path(where, s), actions);
  q_table t(states, actions);
  for (std::size_t s = 0; s < states; ++s) {
    const std::string row_path = join_path(where, s);
    const json& row = (*it)[s];
    for (std::size_t a = 0; a < actions; ++a)
      t(s, a) = detail::read_number(row[a], join_path(row_path, a));
  }
  return t;
}

value_table value_table::parse(const json& j, const std::string& path) {
  detail::expect_header(j, path, "gnp.value_table");
  const std::size_t states = detail::read_count(j, path, "states");
  const auto it = j.find("values");
  const std::string where = join_path(path, "values");
  if (it == j.end()) throw input_error(where, "missing");
  detail::read_array(*it, where, states);
  value_table t(states);
  for (std::size_t s = 0; s < states; ++s)
    t[s] = detail::read_number((*it)[s], join_path(where, s));
  return t;
}

void to_json(json& j, const q_table& t) {
  json values = json::array();
  for (std::size_t s = 0; s < t.states(); ++s) {
    const auto r = t.row(s);
    values.push_back(json(std::vector<double>(r.begin(), r.end())));
  }
  j = json{{"format", "gnp.q_table"},
           {"version", 1},
           {"states", t.states()},
           {"actions", t.actions()},
           {"values", std::move(values)}};
}

void from_json(const json& j, q_table& t) {
  t = q_table::parse(j);
}

void to_json(json& j, const value_table& t) {
  j = json{{"format", "gnp.value_table"},
           {"version", 1},
           {"states", t.states()},
           {"values", t.values()}};
}

void from_json(const json& j, value_table& t) {
  t = value_table::parse(j);
}

}  // namespace gnp::rl

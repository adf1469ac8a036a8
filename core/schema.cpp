#include "core/schema.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "core/error.hpp"

namespace gnp {

std::string to_string(param_type t) {
  switch (t) {
    case param_type::boolean:
      return "boolean";
    case param_type::integer:
      return "integer";
    case param_type::number:
      return "number";
    case param_type::string:
      return "string";
    case param_type::array:
      return "array";
    case param_type::object:
      return "object";
    case param_type::any:
      return "any";
  }
  return "?";
}

schema::schema(std::initializer_list<param_spec> specs) {
  for (const auto& s : specs)
    add(s);
}

schema& schema::add(param_spec spec) {
  if (find(spec.name) != nullptr) throw std::logic_error("duplicate parameter " + spec.name);
  m_params.push_back(std::move(spec));
  return *this;
}

schema& schema::boolean(std::string name, bool def, std::string doc) {
  return add({std::move(name), param_type::boolean, def, {}, {}, {}, std::move(doc)});
}
schema& schema::integer(std::string name, long long def, std::optional<double> min,
                        std::optional<double> max, std::string doc) {
  return add({std::move(name), param_type::integer, def, min, max, {}, std::move(doc)});
}
schema& schema::number(std::string name, double def, std::optional<double> min,
                       std::optional<double> max, std::string doc) {
  return add({std::move(name), param_type::number, def, min, max, {}, std::move(doc)});
}
schema& schema::string(std::string name, std::string def, std::vector<std::string> choices,
                       std::string doc) {
  return add({std::move(name),
              param_type::string,
              std::move(def),
              {},
              {},
              std::move(choices),
              std::move(doc)});
}
schema& schema::any(std::string name, nlohmann::json def, std::string doc) {
  param_spec s{std::move(name), param_type::any, std::move(def), {}, {}, {}, std::move(doc)};
  s.nullable = true;
  return add(std::move(s));
}

const param_spec* schema::find(const std::string& name) const {
  for (const auto& p : m_params)
    if (p.name == name) return &p;
  return nullptr;
}

namespace {

std::string type_name(const nlohmann::json& v) {
  if (v.is_number_integer()) return "integer " + v.dump();
  if (v.is_number()) return "number " + v.dump();
  if (v.is_string()) return "string " + v.dump();
  if (v.is_boolean()) return std::string("boolean ") + (v.get<bool>() ? "true" : "false");
  return std::string(v.type_name());
}

std::string format_bound(double b) {
  std::ostringstream os;
  os << b;
  return os.str();
}

nlohmann::json check_value(const param_spec& spec, const nlohmann::json& v,
                           const std::string& path) {
  if (v.is_null() && (spec.nullable || spec.type == param_type::any)) return v;
  auto fail = [&](const std::string& why) { throw input_error(path, why); };
  switch (spec.type) {
    case param_type::boolean:
      if (!v.is_boolean()) fail("must be a boolean, got " + type_name(v));
      return v;
    case param_type::string:
      if (!v.is_string()) fail("must be a string, got " + type_name(v));
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(),
                                             v.get<std::string>()) == spec.choices.end()) {
        std::string list;
        for (const auto& c : spec.choices)
          list += (list.empty() ? "" : ", ") + c;
        fail("must be one of " + list + ", got \"" + v.get<std::string>() + "\"");
      }
      return v;
    case param_type::array:
      if (!v.is_array()) fail("must be an array, got " + type_name(v));
      return v;
    case param_type::object:
      if (!v.is_object()) fail("must be an object, got " + type_name(v));
      return v;
    case param_type::any:
      return v;
    case param_type::integer:
    case param_type::number:
      break;
  }
  double x = 0.0;
  if (spec.type == param_type::integer) {
    // Integers stay integers (a seed above 2^53 must not be rounded through a double) and must
    // fit a signed 64-bit field; 3.0 is accepted (JSON writers often emit it), 3.5 is not, and
    // a float is an integer only where a double holds every integer (|x| <= 2^53).
    constexpr double exact = 9007199254740992.0;  // 2^53
    long long n = 0;
    if (v.is_number_unsigned()) {
      if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(LLONG_MAX))
        fail("must be at most 9223372036854775807, got " + v.dump());
      n = static_cast<long long>(v.get<std::uint64_t>());
    } else if (v.is_number_integer()) {
      n = v.get<long long>();
    } else if (v.is_number_float() && std::isfinite(v.get<double>()) &&
               std::floor(v.get<double>()) == v.get<double>()) {
      if (std::abs(v.get<double>()) >= 9223372036854775808.0)  // 2^63
        fail("must be an integer of at most 9223372036854775807, got " + v.dump());
      if (std::abs(v.get<double>()) > exact)
        fail(
            "must be an integer of at most 2^53 when written with a fraction or an exponent "
            "(write the digits), got " +
            v.dump());
      n = static_cast<long long>(v.get<double>());
    } else {
      fail("must be an integer, got " + type_name(v));
    }
    if (spec.min && static_cast<double>(n) < *spec.min)
      fail("must be >= " + format_bound(*spec.min) + ", got " + v.dump());
    if (spec.max && static_cast<double>(n) > *spec.max)
      fail("must be <= " + format_bound(*spec.max) + ", got " + v.dump());
    return n;
  } else {
    if (!v.is_number()) fail("must be a number, got " + type_name(v));
    x = v.get<double>();
    if (!std::isfinite(x)) fail("must be finite");
  }
  if (spec.min && x < *spec.min)
    fail("must be >= " + format_bound(*spec.min) + ", got " + v.dump());
  if (spec.max && x > *spec.max)
    fail("must be <= " + format_bound(*spec.max) + ", got " + v.dump());
  return x;
}

}  // namespace

nlohmann::json schema::resolve(const nlohmann::json& given, const std::string& path) const {
  if (!given.is_null() && !given.is_object())
    throw input_error(path, "must be an object, got " + type_name(given));
  nlohmann::json out = nlohmann::json::object();
  if (given.is_object()) {
    for (const auto& [key, value] : given.items()) {
      if (find(key) == nullptr) {
        std::string known;
        for (const auto& p : m_params)
          known += (known.empty() ? "" : ", ") + p.name;
        throw input_error(
            join_path(path, key),
            "unknown key" + (known.empty() ? std::string(" (this takes no parameters)")
                                           : "; known keys: " + known));
      }
    }
  }
  for (const auto& spec : m_params) {
    const std::string field = join_path(path, spec.name);
    if (given.is_object() && given.contains(spec.name)) {
      out[spec.name] = check_value(spec, given.at(spec.name), field);
    } else if (spec.required) {
      throw input_error(field, "is required");
    } else if (spec.default_value.is_null()) {
      out[spec.name] = nullptr;
    } else {
      out[spec.name] = check_value(spec, spec.default_value, field);
    }
  }
  return out;
}

nlohmann::json schema::describe() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : m_params) {
    nlohmann::json d = {{"name", p.name}, {"type", to_string(p.type)}, {"doc", p.doc}};
    if (p.required)
      d["required"] = true;
    else
      d["default"] = p.default_value;
    if (p.min) d["min"] = *p.min;
    if (p.max) d["max"] = *p.max;
    if (!p.choices.empty()) d["choices"] = p.choices;
    out.push_back(std::move(d));
  }
  return out;
}

double get_number(const nlohmann::json& obj, const std::string& key) {
  const auto& v = obj.at(key);
  if (!v.is_number()) throw std::logic_error("parameter " + key + " is not a number");
  return v.get<double>();
}

long long get_integer(const nlohmann::json& obj, const std::string& key) {
  const auto& v = obj.at(key);
  if (!v.is_number()) throw std::logic_error("parameter " + key + " is not an integer");
  return v.get<long long>();
}

}  // namespace gnp

#pragma once
// Parameter schemas: the typed, documented parameters of a plug-in or a config section.
//
// A schema resolves a JSON object given by the user into a complete one: every key known, every
// value of the declared type and inside its range, every missing key filled with its default.
// Unknown keys (usually typos) are refused, never ignored. Messages carry the field's path.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gnp {

enum class param_type { boolean, integer, number, string, array, object, any };

std::string to_string(param_type t);

struct param_spec {
  std::string name;
  param_type type = param_type::number;
  /// The value used when the key is missing. A null default with `required` unset means the
  /// parameter is optional and stays null when absent.
  nlohmann::json default_value;
  std::optional<double> min;         ///< inclusive lower bound for integer and number
  std::optional<double> max;         ///< inclusive upper bound for integer and number
  std::vector<std::string> choices;  ///< allowed values of a string parameter; empty: any
  std::string doc;
  bool required = false;
  bool nullable = false;  ///< null is accepted as a value
};

class schema {
 public:
  schema() = default;
  schema(std::initializer_list<param_spec> specs);

  schema& add(param_spec spec);
  schema& boolean(std::string name, bool def, std::string doc);
  schema& integer(std::string name, long long def, std::optional<double> min,
                  std::optional<double> max, std::string doc);
  schema& number(std::string name, double def, std::optional<double> min, std::optional<double> max,
                 std::string doc);
  schema& string(std::string name, std::string def, std::vector<std::string> choices,
                 std::string doc);
  /// A nested plug-in or free-form value, checked by whoever consumes it.
  schema& any(std::string name, nlohmann::json def, std::string doc);

  /// The complete object for `given` (null counts as an empty object); throws `input_error`
  /// naming `path.key` for an unknown key, a wrong type, a value out of range or a missing
  /// required key. Numbers resolve to doubles, so `1` and `1.0` resolve (and hash) the same.
  nlohmann::json resolve(const nlohmann::json& given, const std::string& path) const;

  const param_spec* find(const std::string& name) const;
  const std::vector<param_spec>& params() const noexcept { return m_params; }
  bool empty() const noexcept { return m_params.empty(); }

  /// Name, type, default, range, choices and doc of every parameter, for `gnp list`.
  nlohmann::json describe() const;

 private:
  std::vector<param_spec> m_params;
};

/// Reads a resolved value with a clear error if a consumer asks for the wrong type.
double get_number(const nlohmann::json& obj, const std::string& key);
long long get_integer(const nlohmann::json& obj, const std::string& key);

}  // namespace gnp

#include "fuzzy/json_format.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "fuzzy/fll.hpp"
#include "fuzzy/number_text.hpp"

namespace gnp::fuzzy {

using nlohmann::json;

namespace {

constexpr const char* format_name = "gnp-fuzzy";
constexpr int format_version = 1;

json number_json(double x) {
  if (std::isfinite(x)) return x;
  return format_number(x);
}

json terms_json(const std::vector<term>& terms) {
  json out = json::array();
  for (const term& t : terms) {
    if (const formula* f = t.function_formula()) {
      out.push_back({{"name", t.name()}, {"type", "Function"}, {"formula", f->text()}});
      continue;
    }
    json p = json::array();
    for (const double x : t.fll_parameters())
      p.push_back(number_json(x));
    out.push_back(
        {{"name", t.name()}, {"type", std::string(to_string(t.kind()))}, {"parameters", p}});
  }
  return out;
}

template <class Optional>
json optional_name(const Optional& o) {
  if (!o) return nullptr;
  return std::string(to_string(*o));
}

class reader {
 public:
  explicit reader(std::string where) : m_where(std::move(where)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw input_error(m_where.empty() ? path : m_where + ": " + path, what);
  }

  const json& field(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join_path(path, key), "missing");
    return *it;
  }
  const json* optional_field(const json& obj, const std::string& key) const {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + j.dump());
    return j.get<std::string>();
  }
  std::string string_or(const json& obj, const std::string& key, const std::string& path,
                        const std::string& def) const {
    const json* j = optional_field(obj, key);
    return j ? string(*j, join_path(path, key)) : def;
  }
  bool boolean_or(const json& obj, const std::string& key, const std::string& path,
                  bool def) const {
    const json* j = optional_field(obj, key);
    if (!j) return def;
    if (!j->is_boolean()) fail(join_path(path, key), "expected true or false, got " + j->dump());
    return j->get<bool>();
  }
  double number(const json& j, const std::string& path) const {
    if (j.is_number()) return j.get<double>();
    if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (j.is_string())
      if (const auto x = parse_number(j.get<std::string>())) return *x;
    fail(path, "expected a number, got " + j.dump());
  }
  const json& array(const json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "expected an array, got " + j.dump());
    return j;
  }

  /// A Function term reads the variables listed before its own (see fuzzy/fll.cpp).
  std::vector<term> terms(const json& obj, const std::string& path,
                          const std::vector<std::string>& inputs,
                          const std::vector<std::string>& outputs) const {
    std::vector<term> out;
    const json* list = optional_field(obj, "terms");
    if (!list) return out;
    const std::string lp = join_path(path, "terms");
    array(*list, lp);
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string tp = join_path(lp, i);
      const json& t = (*list)[i];
      const std::string name = string(field(t, "name", tp), join_path(tp, "name"));
      const std::string type = string(field(t, "type", tp), join_path(tp, "type"));
      const auto kind = parse_term_kind(type);
      if (!kind) fail(join_path(tp, "type"), "unknown term type '" + type + "'");
      if (*kind == term_kind::function) {
        const std::string fp = join_path(tp, "formula");
        const std::string text = string(field(t, "formula", tp), fp);
        try {
          out.emplace_back(name, formula(text, inputs, outputs));
        } catch (const std::invalid_argument& e) {
          fail(fp, "term '" + name + "': bad Function formula '" + text + "': " + e.what());
        }
        continue;
      }
      std::vector<double> parameters;
      const std::string pp = join_path(tp, "parameters");
      const json& p = array(field(t, "parameters", tp), pp);
      for (std::size_t k = 0; k < p.size(); ++k)
        parameters.push_back(number(p[k], join_path(pp, k)));
      try {
        out.emplace_back(name, *kind, std::move(parameters));
      } catch (const std::invalid_argument& e) {
        fail(pp, e.what());
      }
    }
    return out;
  }

  template <class Variable>
  void common(Variable& v, const json& j, const std::string& path,
              const std::vector<std::string>& inputs,
              const std::vector<std::string>& outputs) const {
    v.name = string(field(j, "name", path), join_path(path, "name"));
    v.description = string_or(j, "description", path, "");
    v.enabled = boolean_or(j, "enabled", path, true);
    const std::string rp = join_path(path, "range");
    const json& r = array(field(j, "range", path), rp);
    if (r.size() != 2) fail(rp, "expected [minimum, maximum], got " + r.dump());
    v.minimum = number(r[0], join_path(rp, 0));
    v.maximum = number(r[1], join_path(rp, 1));
    v.lock_range = boolean_or(j, "lock_range", path, false);
    v.terms = terms(j, path, inputs, outputs);
  }

  template <class Variable>
  static std::vector<std::string> names(const std::vector<Variable>& vs) {
    std::vector<std::string> out;
    for (const auto& v : vs)
      out.push_back(v.name);
    return out;
  }

  fuzzy::system read(const json& j) const {
    if (!j.is_object()) fail("", "expected a JSON object describing a fuzzy system");
    if (const json* f = optional_field(j, "format"); f && (!f->is_string() || *f != format_name))
      fail("format", "expected \"gnp-fuzzy\", got " + f->dump());
    if (const json* v = optional_field(j, "version");
        v && (!v->is_number_integer() || v->get<int>() != format_version))
      fail("version", "expected 1, got " + v->dump());
    fuzzy::system s;
    s.name = string_or(j, "name", "", "");
    s.description = string_or(j, "description", "", "");
    // An input's Function term may read any output (its previous value), as in an FLL file
    // where the outputs come first; an output's reads the inputs and the outputs before it.
    std::vector<std::string> output_names;
    if (const json* outs = optional_field(j, "outputs"); outs && outs->is_array())
      for (const json& o : *outs)
        if (const json* n = o.is_object() ? optional_field(o, "name") : nullptr;
            n && n->is_string())
          output_names.push_back(n->get<std::string>());
    const json& inputs = array(field(j, "inputs", ""), "inputs");
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      input_variable v;
      common(v, inputs[i], join_path("inputs", i), names(s.inputs), output_names);
      s.inputs.push_back(std::move(v));
    }
    const json& outputs = array(field(j, "outputs", ""), "outputs");
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const std::string path = join_path("outputs", i);
      const json& o = outputs[i];
      output_variable v;
      common(v, o, path, names(s.inputs), names(s.outputs));
      if (const json* a = optional_field(o, "aggregation")) {
        if (a->is_null()) {
          v.aggregation.reset();
        } else {
          const std::string n = string(*a, join_path(path, "aggregation"));
          const auto norm = parse_s_norm(n);
          if (!norm) fail(join_path(path, "aggregation"), "unknown S-norm '" + n + "'");
          v.aggregation = *norm;
        }
      }
      if (const json* d = optional_field(o, "defuzzifier")) {
        const std::string dp = join_path(path, "defuzzifier");
        if (d->is_null()) {
          v.defuzz.reset();
        } else {
          const std::string n = string(field(*d, "type", dp), join_path(dp, "type"));
          const auto kind = parse_defuzzifier_kind(n);
          if (!kind) fail(join_path(dp, "type"), "unknown defuzzifier '" + n + "'");
          defuzzifier def;
          def.kind = *kind;
          if (const json* r = optional_field(*d, "resolution")) {
            if (!r->is_number_integer() || r->get<long long>() < 1 ||
                r->get<long long>() > 1000000000)
              fail(join_path(dp, "resolution"), "expected an integer >= 1, got " + r->dump());
            def.resolution = r->get<int>();
          }
          if (const json* w = optional_field(*d, "weighted")) {
            const std::string t = string(*w, join_path(dp, "weighted"));
            const auto type = parse_weighted_type(t);
            if (!type)
              fail(join_path(dp, "weighted"),
                   "expected Automatic, TakagiSugeno or Tsukamoto, got '" + t + "'");
            def.type = *type;
          }
          v.defuzz = def;
        }
      }
      if (const json* d = optional_field(o, "default"))
        v.default_value = number(*d, join_path(path, "default"));
      v.lock_previous = boolean_or(o, "lock_previous", path, false);
      s.outputs.push_back(std::move(v));
    }
    if (const json* blocks = optional_field(j, "rule_blocks")) {
      array(*blocks, "rule_blocks");
      for (std::size_t i = 0; i < blocks->size(); ++i) {
        const std::string path = join_path("rule_blocks", i);
        const json& b = (*blocks)[i];
        if (!b.is_object()) fail(path, "expected an object");
        rule_block block;
        block.name = string_or(b, "name", path, "");
        block.description = string_or(b, "description", path, "");
        block.enabled = boolean_or(b, "enabled", path, true);
        auto tnorm = [&](const char* key, std::optional<t_norm>& out) {
          if (const json* n = optional_field(b, key)) {
            if (n->is_null()) {
              out.reset();
              return;
            }
            const std::string name = string(*n, join_path(path, key));
            const auto t = parse_t_norm(name);
            if (!t) fail(join_path(path, key), "unknown T-norm '" + name + "'");
            out = *t;
          }
        };
        tnorm("conjunction", block.conjunction);
        tnorm("implication", block.implication);
        if (const json* n = optional_field(b, "disjunction")) {
          if (n->is_null()) {
            block.disjunction.reset();
          } else {
            const std::string name = string(*n, join_path(path, "disjunction"));
            const auto t = parse_s_norm(name);
            if (!t) fail(join_path(path, "disjunction"), "unknown S-norm '" + name + "'");
            block.disjunction = *t;
          }
        }
        block.activation = string_or(b, "activation", path, "General");
        if (const json* rules = optional_field(b, "rules")) {
          const std::string rp = join_path(path, "rules");
          array(*rules, rp);
          for (std::size_t r = 0; r < rules->size(); ++r) {
            const std::string text = string((*rules)[r], join_path(rp, r));
            try {
              block.rules.push_back(parse_rule(text, s.inputs, s.outputs));
            } catch (const std::invalid_argument& e) {
              fail(join_path(rp, r), e.what());
            }
          }
        }
        s.rule_blocks.push_back(std::move(block));
      }
    }
    try {
      validate(s);
    } catch (const input_error& e) {
      if (m_where.empty()) throw;
      throw input_error(m_where + ": " + e.where(), e.detail());
    }
    return s;
  }

 private:
  std::string m_where;
};

template <class Variable>
json common_json(const Variable& v) {
  return {{"name", v.name},
          {"description", v.description},
          {"enabled", v.enabled},
          {"range", {number_json(v.minimum), number_json(v.maximum)}},
          {"lock_range", v.lock_range},
          {"terms", terms_json(v.terms)}};
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

json to_json(const fuzzy::system& s) {
  json j;
  j["format"] = format_name;
  j["version"] = format_version;
  j["name"] = s.name;
  j["description"] = s.description;
  j["inputs"] = json::array();
  for (const auto& v : s.inputs)
    j["inputs"].push_back(common_json(v));
  j["outputs"] = json::array();
  for (const auto& v : s.outputs) {
    json o = common_json(v);
    o["aggregation"] = optional_name(v.aggregation);
    if (!v.defuzz) {
      o["defuzzifier"] = nullptr;
    } else if (v.defuzz->integral()) {
      o["defuzzifier"] = {{"type", std::string(to_string(v.defuzz->kind))},
                          {"resolution", v.defuzz->resolution}};
    } else {
      o["defuzzifier"] = {{"type", std::string(to_string(v.defuzz->kind))},
                          {"weighted", std::string(to_string(v.defuzz->type))}};
    }
    o["default"] = number_json(v.default_value);
    o["lock_previous"] = v.lock_previous;
    j["outputs"].push_back(std::move(o));
  }
  j["rule_blocks"] = json::array();
  for (const auto& b : s.rule_blocks) {
    json rules = json::array();
    for (const auto& r : b.rules)
      rules.push_back(r.text);
    j["rule_blocks"].push_back({{"name", b.name},
                                {"description", b.description},
                                {"enabled", b.enabled},
                                {"conjunction", optional_name(b.conjunction)},
                                {"disjunction", optional_name(b.disjunction)},
                                {"implication", optional_name(b.implication)},
                                {"activation", b.activation},
                                {"rules", rules}});
  }
  return j;
}

fuzzy::system system_from_json(const json& j, const std::string& where) {
  return reader(where).read(j);
}

fuzzy::system load_system(const std::string& path) {
  if (ends_with(path, ".fll")) return read_fll_file(path);
  if (!ends_with(path, ".json"))
    throw input_error(path, "expected a .fll or .json fuzzy system file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, "cannot open the file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    // Not only syntax errors: a number no double holds (1e400) is an out_of_range error.
    throw input_error(path, "invalid JSON: " + json_error_text(e));
  }
  return system_from_json(j, path);
}

}  // namespace gnp::fuzzy

#include "fuzzy/fll.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "core/error.hpp"
#include "fuzzy/number_text.hpp"

namespace gnp::fuzzy {

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split_words(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t'))
      ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t')
      ++j;
    if (j > i) out.emplace_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string q(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.push_back('\'');
  out.append(s);
  out.push_back('\'');
  return out;
}

struct pending_rule {
  std::size_t block;
  std::string text;
  int line;
};

class fll_reader {
 public:
  explicit fll_reader(std::string_view file) : m_file(file) {}

  fuzzy::system read(std::string_view text) {
    std::size_t start = 0;
    int line_number = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      ++line_number;
      m_line = line_number;
      line(text.substr(start, end - start));
      start = end + 1;
    }
    for (const pending_rule& p : m_rules) {
      m_line = p.line;
      try {
        m_system.rule_blocks[p.block].rules.push_back(
            parse_rule(p.text, m_system.inputs, m_system.outputs));
      } catch (const std::invalid_argument& e) {
        fail(std::string(e.what()) + " in 'rule: " + p.text + "'");
      }
    }
    try {
      validate(m_system);
    } catch (const input_error& e) {
      if (m_file.empty()) throw;
      throw input_error(m_file + ": " + e.where(), e.detail());
    }
    return std::move(m_system);
  }

 private:
  enum class section { none, input, output, rules };

  [[noreturn]] void fail(const std::string& what) const {
    const std::string where =
        m_file.empty() ? "line " + std::to_string(m_line) : m_file + ":" + std::to_string(m_line);
    throw input_error(where, what);
  }

  void line(std::string_view raw) {
    const std::string_view content = trim(raw.substr(0, raw.find('#')));
    if (content.empty()) return;
    const auto colon = content.find(':');
    if (colon == std::string_view::npos) fail("expected 'key: value', got " + q(content));
    const std::string key(trim(content.substr(0, colon)));
    const std::string value(trim(content.substr(colon + 1)));
    if (key == "Engine") {
      m_system.name = value;
      m_section = section::none;
      return;
    }
    if (key == "InputVariable") {
      m_section = section::input;
      m_system.inputs.push_back({});
      m_system.inputs.back().name = value;
      return;
    }
    if (key == "OutputVariable") {
      m_section = section::output;
      m_system.outputs.push_back({});
      m_system.outputs.back().name = value;
      return;
    }
    if (key == "RuleBlock") {
      m_section = section::rules;
      m_system.rule_blocks.push_back({});
      m_system.rule_blocks.back().name = value;
      return;
    }
    switch (m_section) {
      case section::none:
        if (key == "description") {
          m_system.description = value;
          return;
        }
        fail("expected 'Engine:', 'InputVariable:', 'OutputVariable:' or 'RuleBlock:', got " +
             q(key + ":"));
      case section::input:
        input_key(m_system.inputs.back(), key, value);
        return;
      case section::output:
        output_key(m_system.outputs.back(), key, value);
        return;
      case section::rules:
        block_key(m_system.rule_blocks.back(), key, value);
        return;
    }
  }

  bool boolean(const std::string& key, const std::string& value) const {
    if (value == "true") return true;
    if (value == "false") return false;
    fail("expected true or false after '" + key + ":', got " + q(value));
  }

  double number(const std::string& what, const std::string& value) const {
    const auto x = parse_number(value);
    if (!x) fail("expected a number " + what + ", got " + q(value));
    return *x;
  }

  template <class Variable>
  bool common_key(Variable& v, const std::string& key, const std::string& value) {
    if (key == "description") {
      v.description = value;
    } else if (key == "enabled") {
      v.enabled = boolean(key, value);
    } else if (key == "range") {
      const auto words = split_words(value);
      if (words.size() != 2) fail("expected 'range: MINIMUM MAXIMUM', got " + q("range: " + value));
      v.minimum = number("as the minimum of 'range:'", words[0]);
      v.maximum = number("as the maximum of 'range:'", words[1]);
    } else if (key == "lock-range") {
      v.lock_range = boolean(key, value);
    } else if (key == "term") {
      // A Function term sees the variables declared before its own, as fuzzylite's reader,
      // which checks a formula when it reads it, before the variable joins the engine.
      constexpr bool input = std::is_same_v<Variable, input_variable>;
      std::vector<std::string> inputs, outputs;
      for (std::size_t i = 0; i + (input ? 1 : 0) < m_system.inputs.size(); ++i)
        inputs.push_back(m_system.inputs[i].name);
      for (std::size_t i = 0; i + (input ? 0 : 1) < m_system.outputs.size(); ++i)
        outputs.push_back(m_system.outputs[i].name);
      v.terms.push_back(parse_term(value, inputs, outputs));
    } else {
      return false;
    }
    return true;
  }

  term parse_term(const std::string& value, const std::vector<std::string>& inputs,
                  const std::vector<std::string>& outputs) const {
    const auto words = split_words(value);
    if (words.empty()) fail("expected 'term: NAME TYPE PARAMETERS...', got 'term:'");
    if (words.size() < 2)
      fail("expected a term type after " + q("term: " + words[0]) + ", got nothing");
    const auto kind = parse_term_kind(words[1]);
    if (!kind)
      fail("expected a term type after " + q("term: " + words[0]) + ", got " + q(words[1]));
    if (*kind == term_kind::function) {
      // The formula is the rest of the line, spaces included.
      const std::size_t type_at = value.find(words[1], value.find(words[0]) + words[0].size());
      const std::string text(trim(std::string_view(value).substr(type_at + words[1].size())));
      if (text.empty()) fail("term " + q(words[0]) + ": expected a formula after 'Function'");
      try {
        return term(words[0], formula(text, inputs, outputs));
      } catch (const std::invalid_argument& e) {
        fail("term " + q(words[0]) + ": bad Function formula " + q(text) + ": " + e.what());
      }
    }
    std::vector<double> parameters;
    for (std::size_t i = 2; i < words.size(); ++i)
      parameters.push_back(number("as parameter " + std::to_string(i - 1) + " of " +
                                      q("term: " + words[0] + " " + words[1]),
                                  words[i]));
    try {
      return term(words[0], *kind, std::move(parameters));
    } catch (const std::invalid_argument& e) {
      fail("term " + q(words[0]) + ": " + e.what());
    }
  }

  void input_key(input_variable& v, const std::string& key, const std::string& value) {
    if (common_key(v, key, value)) return;
    fail("expected an InputVariable key (description, enabled, range, lock-range, term), got " +
         q(key + ":"));
  }

  void output_key(output_variable& v, const std::string& key, const std::string& value) {
    if (common_key(v, key, value)) return;
    if (key == "default") {
      v.default_value = number("after 'default:'", value);
    } else if (key == "lock-previous" || key == "lock-valid") {
      v.lock_previous = boolean(key, value);
    } else if (key == "aggregation" || key == "accumulation") {
      if (value == "none") {
        v.aggregation.reset();
      } else if (const auto n = parse_s_norm(value)) {
        v.aggregation = *n;
      } else {
        fail("expected an S-norm or none after '" + key + ":', got " + q(value));
      }
    } else if (key == "defuzzifier") {
      const auto words = split_words(value);
      if (words.empty() || words[0] == "none") {
        v.defuzz.reset();
        return;
      }
      const auto kind = parse_defuzzifier_kind(words[0]);
      if (!kind) fail("expected a defuzzifier or none after 'defuzzifier:', got " + q(words[0]));
      defuzzifier d;
      d.kind = *kind;
      if (words.size() > 2) fail("expected the end of the line after " + q(words[1]));
      if (words.size() == 2) {
        if (d.integral()) {
          const double r = number("(the resolution) after " + q(words[0]), words[1]);
          if (!(r >= 1.0 && r <= 1e9))
            fail("expected a resolution >= 1 after " + q(words[0]) + ", got " + q(words[1]));
          d.resolution = static_cast<int>(r);
        } else {
          const auto t = parse_weighted_type(words[1]);
          if (!t)
            fail("expected Automatic, TakagiSugeno or Tsukamoto after " + q(words[0]) + ", got " +
                 q(words[1]));
          d.type = *t;
        }
      }
      v.defuzz = d;
    } else {
      fail(
          "expected an OutputVariable key (description, enabled, range, lock-range, aggregation, "
          "defuzzifier, default, lock-previous, term), got " +
          q(key + ":"));
    }
  }

  void block_key(rule_block& b, const std::string& key, const std::string& value) {
    auto tnorm = [&](std::optional<t_norm>& out) {
      if (value == "none") {
        out.reset();
      } else if (const auto n = parse_t_norm(value)) {
        out = *n;
      } else {
        fail("expected a T-norm or none after '" + key + ":', got " + q(value));
      }
    };
    if (key == "description") {
      b.description = value;
    } else if (key == "enabled") {
      b.enabled = boolean(key, value);
    } else if (key == "conjunction") {
      tnorm(b.conjunction);
    } else if (key == "implication") {
      tnorm(b.implication);
    } else if (key == "disjunction") {
      if (value == "none") {
        b.disjunction.reset();
      } else if (const auto n = parse_s_norm(value)) {
        b.disjunction = *n;
      } else {
        fail("expected an S-norm or none after 'disjunction:', got " + q(value));
      }
    } else if (key == "activation") {
      if (const auto n = parse_t_norm(value)) {
        b.implication = *n;  // fuzzylite 5 spelling of the implication
      } else if (value == "General") {
        b.activation = value;
      } else {
        fail("expected General (the only activation method supported) after 'activation:', got " +
             q(value));
      }
    } else if (key == "rule") {
      m_rules.push_back({m_system.rule_blocks.size() - 1, value, m_line});
    } else {
      fail(
          "expected a RuleBlock key (description, enabled, conjunction, disjunction, "
          "implication, activation, rule), got " +
          q(key + ":"));
    }
  }

  std::string m_file;
  int m_line = 0;
  section m_section = section::none;
  fuzzy::system m_system;
  std::vector<pending_rule> m_rules;
};

std::string numbers(const std::vector<double>& xs) {
  std::string out;
  for (const double x : xs) {
    out.push_back(' ');
    out.append(format_number(x));
  }
  return out;
}

}  // namespace

fuzzy::system parse_fll(std::string_view text, std::string_view file) {
  return fll_reader(file).read(text);
}

fuzzy::system read_fll_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw input_error(path, "cannot read the file");
  return parse_fll(text.str(), path);
}

std::string write_fll(const fuzzy::system& s) {
  std::ostringstream o;
  auto boolean = [](bool b) { return b ? "true" : "false"; };
  o << "Engine: " << s.name << "\n";
  if (!s.description.empty()) o << "description: " << s.description << "\n";
  auto common = [&](const auto& v) {
    if (!v.description.empty()) o << "  description: " << v.description << "\n";
    o << "  enabled: " << boolean(v.enabled) << "\n";
    o << "  range: " << format_number(v.minimum) << " " << format_number(v.maximum) << "\n";
    o << "  lock-range: " << boolean(v.lock_range) << "\n";
  };
  auto terms = [&](const std::vector<term>& ts) {
    for (const term& t : ts) {
      o << "  term: " << t.name() << " " << to_string(t.kind());
      if (const formula* f = t.function_formula())
        o << " " << f->text() << "\n";
      else
        o << numbers(t.fll_parameters()) << "\n";
    }
  };
  auto input = [&](const input_variable& v) {
    o << "InputVariable: " << v.name << "\n";
    common(v);
    terms(v.terms);
  };
  auto output = [&](const output_variable& v) {
    o << "OutputVariable: " << v.name << "\n";
    common(v);
    o << "  aggregation: " << (v.aggregation ? to_string(*v.aggregation) : "none") << "\n";
    o << "  defuzzifier: ";
    if (!v.defuzz)
      o << "none";
    else if (v.defuzz->integral())
      o << to_string(v.defuzz->kind) << " " << v.defuzz->resolution;
    else
      o << to_string(v.defuzz->kind) << " " << to_string(v.defuzz->type);
    o << "\n";
    o << "  default: " << format_number(v.default_value) << "\n";
    o << "  lock-previous: " << boolean(v.lock_previous) << "\n";
    terms(v.terms);
  };
  // Inputs first, unless a Function term reads a variable not written yet (an input term reading
  // an output): then each variable goes as soon as what its formulas read is written, which keeps
  // the file readable whenever the order it was read in was.
  std::size_t ni = 0, no = 0;
  auto ready = [&](const auto& v) {
    for (const term& t : v.terms)
      if (const formula* f = t.function_formula())
        for (const formula_variable& r : f->variables())
          if ((r.from == formula_variable::source::input && r.index >= ni) ||
              (r.from == formula_variable::source::output && r.index >= no))
            return false;
    return true;
  };
  while (ni < s.inputs.size() || no < s.outputs.size()) {
    const bool input_ready = ni < s.inputs.size() && ready(s.inputs[ni]);
    if (input_ready || no == s.outputs.size() || !ready(s.outputs[no]))
      ni < s.inputs.size() ? input(s.inputs[ni++]) : output(s.outputs[no++]);
    else
      output(s.outputs[no++]);
  }
  for (const auto& b : s.rule_blocks) {
    o << "RuleBlock: " << b.name << "\n";
    if (!b.description.empty()) o << "  description: " << b.description << "\n";
    o << "  enabled: " << boolean(b.enabled) << "\n";
    o << "  conjunction: " << (b.conjunction ? to_string(*b.conjunction) : "none") << "\n";
    o << "  disjunction: " << (b.disjunction ? to_string(*b.disjunction) : "none") << "\n";
    o << "  implication: " << (b.implication ? to_string(*b.implication) : "none") << "\n";
    o << "  activation: " << b.activation << "\n";
    for (const rule& r : b.rules)
      o << "  rule: " << r.text << "\n";
  }
  return o.str();
}

}  // namespace gnp::fuzzy

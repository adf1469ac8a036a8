#include "fuzzy/system.hpp"

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "fuzzy/number_text.hpp"

namespace gnp::fuzzy {

namespace {

template <class Variable>
std::optional<std::size_t> find_term_in(const Variable& v, std::string_view name) noexcept {
  for (std::size_t i = 0; i < v.terms.size(); ++i)
    if (v.terms[i].name() == name) return i;
  return std::nullopt;
}

template <class Variable>
void check_variable(const Variable& v, const std::string& where) {
  if (v.name.empty()) throw input_error(where, "a variable needs a name");
  if (std::isnan(v.minimum) || std::isnan(v.maximum) || v.minimum > v.maximum)
    throw input_error(where, "range: expected minimum <= maximum, got " + format_number(v.minimum) +
                                 " " + format_number(v.maximum));
  std::set<std::string> names;
  for (const auto& t : v.terms) {
    if (t.name().empty()) throw input_error(where, "a term needs a name");
    if (!names.insert(t.name()).second)
      throw input_error(where, "term '" + t.name() + "' defined twice");
  }
}

// A formula refers to variables by position; a system edited after it was read must still have
// them there.
template <class Variable>
void check_formulas(const Variable& v, const system& s, const std::string& where) {
  for (const auto& t : v.terms) {
    const formula* f = t.function_formula();
    if (!f) continue;
    for (const formula_variable& r : f->variables()) {
      using src = formula_variable::source;
      const bool ok =
          r.from == src::x ||
          (r.from == src::input && r.index < s.inputs.size() && s.inputs[r.index].name == r.name) ||
          (r.from == src::output && r.index < s.outputs.size() &&
           s.outputs[r.index].name == r.name);
      if (!ok)
        throw input_error(where, "term '" + t.name() + "': the formula '" + f->text() +
                                     "' reads '" + r.name + "', which is not that variable");
    }
  }
}

bool has_operator(const rule& r, condition_token::type kind) {
  for (const auto& t : r.condition)
    if (t.kind == kind) return true;
  return false;
}

}  // namespace

std::optional<std::size_t> input_variable::find_term(std::string_view n) const noexcept {
  return find_term_in(*this, n);
}
std::optional<std::size_t> output_variable::find_term(std::string_view n) const noexcept {
  return find_term_in(*this, n);
}

std::optional<std::size_t> system::find_input(std::string_view n) const noexcept {
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (inputs[i].name == n) return i;
  return std::nullopt;
}
std::optional<std::size_t> system::find_output(std::string_view n) const noexcept {
  for (std::size_t i = 0; i < outputs.size(); ++i)
    if (outputs[i].name == n) return i;
  return std::nullopt;
}

void validate(const system& s) {
  if (s.inputs.empty()) throw input_error("Engine " + s.name, "the system has no input variable");
  if (s.outputs.empty()) throw input_error("Engine " + s.name, "the system has no output variable");
  std::set<std::string> names;
  for (const auto& v : s.inputs) {
    const std::string where = "InputVariable " + v.name;
    check_variable(v, where);
    check_formulas(v, s, where);
    if (!names.insert(v.name).second) throw input_error(where, "variable defined twice");
  }
  for (const auto& v : s.outputs) {
    const std::string where = "OutputVariable " + v.name;
    check_variable(v, where);
    check_formulas(v, s, where);
    if (!names.insert(v.name).second) throw input_error(where, "variable defined twice");
    if (v.terms.empty()) throw input_error(where, "an output variable needs at least one term");
    if (!v.defuzz) throw input_error(where, "defuzzifier: an output variable needs one");
    if (v.defuzz->integral()) {
      if (v.defuzz->resolution < 1)
        throw input_error(where, "defuzzifier: resolution must be >= 1, got " +
                                     std::to_string(v.defuzz->resolution));
      if (!v.aggregation)
        throw input_error(where, "aggregation: " + std::string(to_string(v.defuzz->kind)) +
                                     " needs an aggregation operator, got none");
    }
  }
  for (std::size_t b = 0; b < s.rule_blocks.size(); ++b) {
    const rule_block& block = s.rule_blocks[b];
    const std::string where =
        "RuleBlock " + (block.name.empty() ? std::to_string(b + 1) : block.name);
    if (block.activation != "General")
      throw input_error(where,
                        "activation: only General is supported, got '" + block.activation + "'");
    for (const rule& r : block.rules) {
      const std::string rw = where + ": rule '" + r.text + "'";
      for (const auto& t : r.condition) {
        if (t.kind != condition_token::type::proposition) continue;
        const auto& p = t.prop;
        const std::size_t nv = p.output ? s.outputs.size() : s.inputs.size();
        if (p.variable >= nv) throw input_error(rw, "variable index out of range");
        const std::size_t nt =
            p.output ? s.outputs[p.variable].terms.size() : s.inputs[p.variable].terms.size();
        const bool any = !p.hedges.empty() && p.hedges.back() == hedge::any;
        if (!any && p.term >= nt) throw input_error(rw, "term index out of range");
      }
      if (r.condition.empty() || r.conclusions.empty())
        throw input_error(rw, "a rule needs a condition and a conclusion");
      if (has_operator(r, condition_token::type::and_op) && !block.conjunction)
        throw input_error(
            where, "conjunction: the rule '" + r.text + "' uses 'and' but the conjunction is none");
      if (has_operator(r, condition_token::type::or_op) && !block.disjunction)
        throw input_error(
            where, "disjunction: the rule '" + r.text + "' uses 'or' but the disjunction is none");
      for (const auto& c : r.conclusions) {
        if (!c.output || c.variable >= s.outputs.size() ||
            c.term >= s.outputs[c.variable].terms.size())
          throw input_error(rw, "conclusion out of range");
        if (s.outputs[c.variable].defuzz->integral() && !block.implication)
          throw input_error(where, "implication: the rule '" + r.text + "' concludes on '" +
                                       s.outputs[c.variable].name +
                                       "', whose defuzzifier needs an implication, got none");
      }
    }
  }
}

}  // namespace gnp::fuzzy

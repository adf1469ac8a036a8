#include "fuzzy/rule.hpp"

#include <stdexcept>

#include "fuzzy/number_text.hpp"

namespace gnp::fuzzy {

namespace {

std::vector<std::string> tokenize(std::string_view text, bool split_parentheses) {
  std::vector<std::string> out;
  std::string current;
  auto flush = [&] {
    if (!current.empty()) out.push_back(std::move(current));
    current.clear();
  };
  for (const char c : text) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      flush();
    } else if (split_parentheses && (c == '(' || c == ')')) {
      flush();
      out.emplace_back(1, c);
    } else {
      current += c;
    }
  }
  flush();
  return out;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

class condition_parser {
 public:
  condition_parser(const std::vector<std::string>& tokens, const std::vector<input_variable>& in,
                   const std::vector<output_variable>& out)
      : m_tokens(tokens), m_inputs(in), m_outputs(out) {}

  std::vector<condition_token> parse() {
    if (m_tokens.empty()) throw std::invalid_argument("expected a condition after 'if'");
    parse_or();
    if (m_pos < m_tokens.size())
      throw std::invalid_argument("expected 'and', 'or' or 'then', got " + quoted(m_tokens[m_pos]));
    return std::move(m_postfix);
  }

 private:
  static constexpr int max_nesting = 64;

  const std::string* peek() const { return m_pos < m_tokens.size() ? &m_tokens[m_pos] : nullptr; }
  std::string previous() const { return m_pos == 0 ? "if" : m_tokens[m_pos - 1]; }

  void parse_or() {
    parse_and();
    while (peek() && *peek() == "or") {
      ++m_pos;
      parse_and();
      m_postfix.push_back({condition_token::type::or_op, {}});
    }
  }
  void parse_and() {
    parse_primary();
    while (peek() && *peek() == "and") {
      ++m_pos;
      parse_primary();
      m_postfix.push_back({condition_token::type::and_op, {}});
    }
  }
  void parse_primary() {
    const std::string* t = peek();
    if (!t) throw std::invalid_argument("expected a variable after " + quoted(previous()));
    if (*t == "(") {
      // The parser recurses once per level: a bound keeps a hostile file from exhausting the
      // stack (real rule bases nest a few levels).
      if (++m_depth > max_nesting)
        throw std::invalid_argument("parentheses nested more than " + std::to_string(max_nesting) +
                                    " deep");
      ++m_pos;
      parse_or();
      --m_depth;
      if (!peek() || *peek() != ")")
        throw std::invalid_argument("expected ')' after " + quoted(previous()) +
                                    (peek() ? ", got " + quoted(*peek()) : std::string()));
      ++m_pos;
      return;
    }
    condition_token tok;
    tok.prop = parse_proposition();
    m_postfix.push_back(std::move(tok));
  }

  proposition parse_proposition() {
    const std::string& name = m_tokens[m_pos];
    proposition p;
    const std::vector<term>* terms = nullptr;
    bool found = false;
    for (std::size_t i = 0; i < m_inputs.size() && !found; ++i)
      if (m_inputs[i].name == name) {
        p.output = false;
        p.variable = i;
        terms = &m_inputs[i].terms;
        found = true;
      }
    for (std::size_t i = 0; i < m_outputs.size() && !found; ++i)
      if (m_outputs[i].name == name) {
        p.output = true;
        p.variable = i;
        terms = &m_outputs[i].terms;
        found = true;
      }
    if (!found)
      throw std::invalid_argument("expected an input or output variable after " +
                                  quoted(previous()) + ", got " + quoted(name));
    ++m_pos;
    if (!peek() || *peek() != "is")
      throw std::invalid_argument("expected 'is' after " + quoted(name) +
                                  (peek() ? ", got " + quoted(*peek()) : std::string()));
    ++m_pos;
    while (true) {
      const std::string* t = peek();
      if (!t)
        throw std::invalid_argument("expected a hedge or a term of " + quoted(name) + " after " +
                                    quoted(previous()));
      if (const auto h = parse_hedge(*t)) {
        p.hedges.push_back(*h);
        ++m_pos;
        if (*h == hedge::any) return p;
        continue;
      }
      for (std::size_t k = 0; k < terms->size(); ++k)
        if ((*terms)[k].name() == *t) {
          p.term = k;
          ++m_pos;
          return p;
        }
      throw std::invalid_argument("expected a hedge or a term of " + quoted(name) + " after " +
                                  quoted(previous()) + ", got " + quoted(*t));
    }
  }

  const std::vector<std::string>& m_tokens;
  const std::vector<input_variable>& m_inputs;
  const std::vector<output_variable>& m_outputs;
  std::size_t m_pos = 0;
  int m_depth = 0;
  std::vector<condition_token> m_postfix;
};

std::vector<proposition> parse_conclusions(const std::vector<std::string>& tokens,
                                           const std::vector<output_variable>& outputs) {
  if (tokens.empty()) throw std::invalid_argument("expected a conclusion after 'then'");
  std::vector<proposition> out;
  std::size_t pos = 0;
  auto previous = [&] { return pos == 0 ? std::string("then") : tokens[pos - 1]; };
  while (true) {
    if (pos >= tokens.size())
      throw std::invalid_argument("expected an output variable after " + quoted(previous()));
    const std::string& name = tokens[pos];
    proposition p;
    p.output = true;
    bool found = false;
    for (std::size_t i = 0; i < outputs.size() && !found; ++i)
      if (outputs[i].name == name) {
        p.variable = i;
        found = true;
      }
    if (!found)
      throw std::invalid_argument("expected an output variable after " + quoted(previous()) +
                                  ", got " + quoted(name));
    ++pos;
    if (pos >= tokens.size() || tokens[pos] != "is")
      throw std::invalid_argument("expected 'is' after " + quoted(name) +
                                  (pos < tokens.size() ? ", got " + quoted(tokens[pos]) : ""));
    ++pos;
    const auto& terms = outputs[p.variable].terms;
    bool have_term = false;
    while (!have_term) {
      if (pos >= tokens.size())
        throw std::invalid_argument("expected a hedge or a term of " + quoted(name) + " after " +
                                    quoted(previous()));
      const std::string& t = tokens[pos];
      if (const auto h = parse_hedge(t); h && *h != hedge::any) {
        p.hedges.push_back(*h);
        ++pos;
        continue;
      }
      for (std::size_t k = 0; k < terms.size() && !have_term; ++k)
        if (terms[k].name() == t) {
          p.term = k;
          have_term = true;
        }
      if (!have_term)
        throw std::invalid_argument("expected a hedge or a term of " + quoted(name) + " after " +
                                    quoted(previous()) + ", got " + quoted(t));
      ++pos;
    }
    out.push_back(std::move(p));
    if (pos == tokens.size()) return out;
    if (tokens[pos] != "and")
      throw std::invalid_argument("expected 'and' or 'with' after " + quoted(previous()) +
                                  ", got " + quoted(tokens[pos]));
    ++pos;
  }
}

}  // namespace

rule parse_rule(std::string_view text, const std::vector<input_variable>& inputs,
                const std::vector<output_variable>& outputs) {
  rule r;
  r.text = std::string(text);
  const std::vector<std::string> tokens = tokenize(text.substr(0, text.find('#')), true);
  if (tokens.empty() || tokens.front() != "if")
    throw std::invalid_argument("expected a rule starting with 'if', got " +
                                (tokens.empty() ? std::string("nothing") : quoted(tokens.front())));
  std::vector<std::string> condition, conclusion;
  std::size_t i = 1;
  for (; i < tokens.size() && tokens[i] != "then"; ++i)
    condition.push_back(tokens[i]);
  if (i == tokens.size()) throw std::invalid_argument("expected 'then' in the rule");
  for (++i; i < tokens.size() && tokens[i] != "with"; ++i)
    conclusion.push_back(tokens[i]);
  if (i < tokens.size()) {
    if (i + 1 >= tokens.size())
      throw std::invalid_argument("expected a number (the rule's weight) after 'with'");
    const auto w = parse_number(tokens[i + 1]);
    if (!w)
      throw std::invalid_argument("expected a number (the rule's weight) after 'with', got " +
                                  quoted(tokens[i + 1]));
    r.weight = *w;
    if (i + 2 < tokens.size())
      throw std::invalid_argument("expected the end of the rule after the weight, got " +
                                  quoted(tokens[i + 2]));
  }
  for (const auto& t : conclusion)
    if (t == "(" || t == ")")
      throw std::invalid_argument("unexpected " + quoted(t) + " in the conclusion");
  r.condition = condition_parser(condition, inputs, outputs).parse();
  r.conclusions = parse_conclusions(conclusion, outputs);
  return r;
}

}  // namespace gnp::fuzzy

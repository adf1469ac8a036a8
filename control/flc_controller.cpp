#include "control/flc_controller.hpp"

#include <algorithm>
#include <cstdio>
#include <span>
#include <vector>

#include "control/shipped_systems.hpp"
#include "fuzzy/hedge.hpp"
#include "fuzzy/norm.hpp"

namespace gnp::control {

flc_controller::flc_controller(const fuzzy::system& s, const std::string& where)
    : m_system(s, where),
      m_steer(m_system.output_index("steering")),
      m_speed(m_system.output_index("speed")) {}

namespace {

/// The degree of a rule's condition for `inputs`, the way the engine evaluates it (outputs in a
/// condition count as 0: the FLCs do not use them).
double condition_degree(const fuzzy::system& sys, const fuzzy::rule_block& block,
                        const fuzzy::rule& r, std::span<const double> inputs) {
  std::vector<double> stack;
  for (const fuzzy::condition_token& t : r.condition) {
    if (t.kind == fuzzy::condition_token::type::proposition) {
      const fuzzy::proposition& p = t.prop;
      double mu = 0.0;
      if (!p.output && p.variable < sys.inputs.size() && sys.inputs[p.variable].enabled) {
        const fuzzy::input_variable& v = sys.inputs[p.variable];
        bool any = false;
        for (const fuzzy::hedge h : p.hedges)
          any = any || h == fuzzy::hedge::any;
        if (!any) {
          double x = inputs[p.variable];
          if (v.lock_range) x = std::clamp(x, v.minimum, v.maximum);
          mu = v.terms[p.term].membership(x, inputs);
        }
        for (auto h = p.hedges.rbegin(); h != p.hedges.rend(); ++h)
          mu = fuzzy::apply(*h, mu);
      }
      stack.push_back(mu);
      continue;
    }
    if (stack.size() < 2) return 0.0;
    const double b = stack.back();
    stack.pop_back();
    const double a = stack.back();
    stack.back() = t.kind == fuzzy::condition_token::type::and_op
                       ? fuzzy::compute(block.conjunction.value_or(fuzzy::t_norm::minimum), a, b)
                       : fuzzy::compute(block.disjunction.value_or(fuzzy::s_norm::maximum), a, b);
  }
  return stack.empty() ? 0.0 : stack.back();
}

}  // namespace

std::string flc_controller::describe_last_action() const {
  const fuzzy::system& sys = m_system.definition();
  const std::span<const double> inputs = m_system.last_inputs();
  if (inputs.size() != sys.inputs.size()) return {};
  const fuzzy::rule* best = nullptr;
  double best_degree = 0.0;
  std::size_t best_number = 0, number = 0, firing = 0;
  for (const fuzzy::rule_block& block : sys.rule_blocks) {
    if (!block.enabled) continue;
    for (const fuzzy::rule& r : block.rules) {
      ++number;
      const double degree = r.weight * condition_degree(sys, block, r, inputs);
      if (!(degree > 1e-6)) continue;
      ++firing;
      if (best == nullptr || degree > best_degree) {
        best = &r;
        best_degree = degree;
        best_number = number;
      }
    }
  }
  if (best == nullptr) return {};
  char strength[32];
  std::snprintf(strength, sizeof strength, "%.2f", best_degree);
  return "rule " + std::to_string(best_number) + " (" + strength + "): " + best->text + "; " +
         std::to_string(firing) + (firing == 1 ? " rule fires" : " rules fire");
}

namespace {

void add(const char* id, const char* doc, const char* default_system) {
  sim::controller_registry().add(
      {id, doc,
       gnp::schema().string("system", default_system, {},
                            "fuzzy system file (FLL or JSON) with steering and speed outputs"),
       [](const nlohmann::json& p) -> sim::controller_ptr {
         const std::string path = p.at("system").get<std::string>();
         try {
           return std::make_unique<flc_controller>(load_fuzzy_system(path), path);
         } catch (const input_error& e) {
           throw input_error("system", e.what());
         }
       }});
}

[[maybe_unused]] const bool flc_controller_registered = [] {
  add("flc-pursuit",
      "hand-calibrated fuzzy ball pursuit: steering and speed from the ball angle and distance",
      "configs/fuzzy/flc-pursuit.fll");
  add("flc-avoid",
      "hand-calibrated fuzzy wall avoidance: steering and speed from the nearest wall's angle and "
      "distance",
      "configs/fuzzy/flc-avoid.fll");
  return true;
}();

}  // namespace
}  // namespace gnp::control

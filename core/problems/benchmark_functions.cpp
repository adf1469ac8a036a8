#include "core/problems/benchmark_functions.hpp"

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace gnp {

double evaluate_function(benchmark_function f, const std::vector<double>& x) noexcept {
  double sum = 0;
  const std::size_t n = x.size();
  switch (f) {
    case benchmark_function::sphere:
      for (const double v : x)
        sum += v * v;
      return sum;
    case benchmark_function::rastrigin:
      sum = 10.0 * static_cast<double>(n);
      for (const double v : x)
        sum += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
      return sum;
    case benchmark_function::rosenbrock:
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const double a = x[i + 1] - x[i] * x[i], b = 1.0 - x[i];
        sum += 100.0 * a * a + b * b;
      }
      return sum;
  }
  return sum;
}

benchmark_function_problem::benchmark_function_problem(benchmark_function f, std::size_t dimension,
                                                       int cost_iterations)
    : m_function(f), m_dimension(dimension), m_cost_iterations(cost_iterations) {}

evaluation benchmark_function_problem::evaluate(real_vector& genome,
                                                const eval_context& ctx) const {
  evaluation e;
  evaluate_into(genome, ctx, e);
  return e;
}

void benchmark_function_problem::evaluate_into(real_vector& genome, const eval_context&,
                                               evaluation& out) const {
  if (genome.values.size() != m_dimension)
    throw std::runtime_error("genome has " + std::to_string(genome.values.size()) +
                             " coordinates, expected " + std::to_string(m_dimension));
  double value = evaluate_function(m_function, genome.values);
  // Synthetic cost: repeat the evaluation, feeding the result back so it cannot be elided.
  if (m_cost_iterations > 1) {
    std::vector<double> shifted = genome.values;
    for (int k = 1; k < m_cost_iterations; ++k) {
      shifted[0] = genome.values[0] + value * 1e-300;
      value = evaluate_function(m_function, shifted);
    }
  }
  if (!std::isfinite(value)) throw std::runtime_error("function value is not finite");
  out.fitness = -value;
  out.objectives.assign(1, value);
  out.used.clear();
}

namespace {

[[maybe_unused]] const bool benchmark_functions_registered = [] {
  auto add = [](const char* id, const char* doc, benchmark_function f) {
    problem_registry<real_vector>().add(
        {id, doc,
         schema().integer("cost_iterations", 1, 1, 10000000,
                          "repeat the computation this many times (synthetic cost)"),
         [f](const nlohmann::json& p,
             const real_vector_space& space) -> std::unique_ptr<problem<real_vector>> {
           return std::make_unique<benchmark_function_problem>(
               f, space.dimension(), static_cast<int>(p.at("cost_iterations").get<long long>()));
         }});
  };
  add("sphere", "Sphere function, minimised (fitness = -sum x^2).", benchmark_function::sphere);
  add("rastrigin", "Rastrigin function, minimised.", benchmark_function::rastrigin);
  add("rosenbrock", "Rosenbrock function, minimised.", benchmark_function::rosenbrock);
  return true;
}();

}  // namespace
}  // namespace gnp

#pragma once
// Classic continuous test functions on the real-vector genome, minimised: the fitness is minus
// the function value, and objective 0 is the value itself.
//   sphere      f(x) = sum x_i^2                                   minimum 0 at 0
//   rastrigin   f(x) = 10 n + sum (x_i^2 - 10 cos(2 pi x_i))       minimum 0 at 0
//   rosenbrock  f(x) = sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2   minimum 0 at 1
// `cost_iterations` repeats the computation, to emulate an expensive fitness in benchmarks.

#include <string>

#include "core/genomes/real_vector.hpp"
#include "core/problem.hpp"

namespace gnp {

enum class benchmark_function { sphere, rastrigin, rosenbrock };

double evaluate_function(benchmark_function f, const std::vector<double>& x) noexcept;

class benchmark_function_problem final : public problem<real_vector> {
 public:
  benchmark_function_problem(benchmark_function f, std::size_t dimension, int cost_iterations);
  evaluation evaluate(real_vector& genome, const eval_context& ctx) const override;
  void evaluate_into(real_vector& genome, const eval_context& ctx, evaluation& out) const override;
  std::vector<std::string> objective_names() const override { return {"value"}; }

 private:
  benchmark_function m_function;
  std::size_t m_dimension;
  int m_cost_iterations;
};

}  // namespace gnp

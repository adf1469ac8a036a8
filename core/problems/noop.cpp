// `noop`: a problem whose evaluation does nothing, to measure the framework's own overhead.

#include "core/genomes/real_vector.hpp"
#include "core/problem.hpp"

namespace gnp {
namespace {

class noop_problem final : public problem<real_vector> {
 public:
  evaluation evaluate(real_vector&, const eval_context&) const override { return {0.0, {}, {}}; }
};

[[maybe_unused]] const bool noop_registered = [] {
  problem_registry<real_vector>().add(
      {"noop", "Fitness 0 at no cost; measures the framework's overhead.", schema(),
       [](const nlohmann::json&, const real_vector_space&)
           -> std::unique_ptr<problem<real_vector>> { return std::make_unique<noop_problem>(); }});
  return true;
}();

}  // namespace
}  // namespace gnp

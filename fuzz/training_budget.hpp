#pragma once
// How much node training an input asks for. A checkpoint's config can name `trained` controllers
// (control/trained_controller.hpp), which are trained when the run resumes: the shipped flagship
// configs train for about 40 s under the sanitizers, and a mutated `steps` can ask for hours.
// Fuzzing spends its time on reading input, so the checkpoint target resumes nothing that would
// train for more than `max_training_steps` steps; such an input is only read.

#include <cstdint>

#include <nlohmann/json.hpp>

namespace gnp::fuzz {

inline constexpr std::uint64_t max_training_steps = 20000;

/// Training steps of every `trained` controller in `j` (its `train.steps`, or the default of
/// 120000 when a training config gives none), saturating.
inline std::uint64_t training_steps(const nlohmann::json& j) {
  std::uint64_t total = 0;
  auto add = [&](std::uint64_t n) { total = n > UINT64_MAX - total ? UINT64_MAX : total + n; };
  if (j.is_object()) {
    const auto id = j.find("id");
    const auto params = j.find("params");
    if (id != j.end() && *id == "trained" && params != j.end() && params->is_object()) {
      const auto train = params->find("train");
      if (train != params->end() && train->is_object()) {
        const auto steps = train->find("steps");
        add(steps == train->end()         ? 120000
            : steps->is_number_unsigned() ? steps->get<std::uint64_t>()
                                          : UINT64_MAX);
      }
    }
  }
  if (j.is_structured())
    for (const auto& child : j)
      add(training_steps(child));
  return total;
}

}  // namespace gnp::fuzz

#pragma once
// `combined`: several fitness functions scored on the same episode and combined into one score,
// as a weighted sum or by a fuzzy system.
//
//   "fitness": {"id": "combined", "params": {
//       "mode": "weighted",                       // or "fuzzy"
//       "parts": [{"fitness": "ball-pursuit-fuzzy", "weight": 1, "name": "pursuit"},
//                 {"fitness": {"id": "wall-avoidance", "params": {"close_m": 0.04}},
//                  "weight": 1, "name": "walls"},
//                 {"fitness": "speed-control", "weight": 0.5, "name": "speed"}],
//       "file": "configs/fuzzy/fitness_combined.fll", "output": "score"}}   // fuzzy mode only
//
// With part scores s_i and weights w_i:
//   weighted: score = sum_i w_i * s_i
//   fuzzy:    score = F(w_1 s_1, ..., w_n s_n), the `output` variable of the system in `file`
//             whose input variables are named after the parts (every input must be a part and
//             every part an input); a non-finite output counts as 0.
// The parts above are the defaults: ball pursuit (its reach bonus dominating), wall avoidance
// and speed control, so reaching balls while keeping off the walls scores high and standing
// still low.
//
// A part is {fitness: an id or {id, params}, weight (default 1), name (default the fitness id;
// letters, digits and '_', not starting with a digit, unique)}. Objectives: each part's score
// under its name, then every part's own objectives as `name.objective`.

#include <memory>
#include <string>
#include <vector>

#include "fitness/fitness_function.hpp"
#include "fuzzy/compiled_engine.hpp"

namespace gnp::fitness {

struct combined_part {
  std::string name;
  double weight = 1.0;
  fitness_function_ptr fitness;
};

/// The fuzzy combination: a compiled system, the part feeding each of its inputs, the output.
struct combined_fuzzy {
  std::shared_ptr<const fuzzy::compiled_engine> engine;
  std::vector<std::size_t> part_of_input;
  std::size_t output = 0;
};

class combined final : public fitness_function {
 public:
  /// Weighted sum of the parts (at least one).
  explicit combined(std::vector<combined_part> parts);
  /// Fuzzy combination of the parts.
  combined(std::vector<combined_part> parts, combined_fuzzy fuzzy);

  std::vector<std::string> objective_names() const override;
  void begin() override;
  void observe(const sim::observation& before, const sim::command& cmd,
               const sim::observation& after) noexcept override;
  episode_score finish() override;
  fitness_function_ptr clone() const override;

 private:
  std::vector<combined_part> m_parts;
  bool m_fuzzy = false;
  combined_fuzzy m_combination;
  fuzzy::compiled_engine::state m_state;
};

}  // namespace gnp::fitness

#pragma once
// `fuzzy-rules`: a fitness function defined by a fuzzy rule base, so a new one needs only a
// config and an FLL file.
//
// Each step, every input variable of the FLL system receives one per-step feature (the fixed
// set of step_features.hpp, chosen by `inputs`), and the system's `output` variable is that
// step's score y_t (a non-finite output, e.g. no rule fired and the default is NaN, counts as 0):
//
//   score = (1 / |S|) * sum_{t in S} y_t  +  reach_bonus * balls_reached      (first term 0 when
//                                                                            S is empty)
//
// where S is the set of scored steps: every step, except that a step where the ball was reached
// or respawned is left out when an input reads `ball_distance_change_m` or `ball_approach_mps`
// (the distance jumps to the new ball; the reach earns `reach_bonus` instead).
//
// Objectives: mean_step_score (NaN when S is empty), balls_reached, then `mean_<feature>` for
// every distinct feature the inputs read, in the order of the system's input variables: the mean
// of the raw feature value (before the variable's lock-range) over S.
//
// Parameters: `file` (FLL or JSON system; shipped `configs/fuzzy/*.fll` paths work from any
// directory), `inputs` (object: input variable name -> feature name; every input variable must
// be mapped), `output` (output variable name), `reach_bonus` (per ball reached), `close_m` (the
// clearance of the `close_to_wall` feature). The defaults are those of `ball-pursuit-fuzzy`
// (ball_pursuit_fuzzy.hpp). Errors name the field: `inputs.angle: unknown feature 'angel'; ...`.
//
// The compiled system is shared (immutable) between clones; each clone owns its engine state,
// which begin() restarts, so an episode's score never depends on the ones before it.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/schema.hpp"
#include "fitness/fitness_function.hpp"
#include "fitness/functions/step_features.hpp"
#include "fuzzy/compiled_engine.hpp"

namespace gnp::fitness {

struct fuzzy_rules_options {
  std::string file;
  std::map<std::string, std::string> inputs;  ///< FLL input variable -> step feature name
  std::string output;
  double reach_bonus = 0.0;  ///< added per ball reached
  double close_m = 0.05;     ///< `close_to_wall`: robot body closer than this to a wall, m
};

/// The parameter schema of a fuzzy-rule fitness function with these defaults.
schema fuzzy_rules_schema(const fuzzy_rules_options& defaults);
/// Options from parameters resolved by that schema; throws input_error at `inputs` or
/// `inputs.<name>` for a value that is not a feature name (string).
fuzzy_rules_options fuzzy_rules_options_from_json(const nlohmann::json& params);

using fitness_function_registry_entry = gnp::registry<fitness_function_ptr>::entry;

/// The registry entry of a fuzzy-rule fitness function called `id` with these defaults: how
/// presets such as `ball-pursuit-fuzzy` register. Resolving its parameters already loads the
/// system and checks the mapping, so a bad file is reported by `gnp config validate`.
fitness_function_registry_entry fuzzy_rules_entry(std::string id, std::string doc,
                                                  const fuzzy_rules_options& defaults);

class fuzzy_rules final : public fitness_function {
 public:
  /// Loads and compiles the system; throws input_error at `file` (unreadable or invalid system),
  /// `inputs.<name>` (unknown feature or input variable), `inputs` (an input variable without a
  /// feature) or `output` (unknown output variable).
  explicit fuzzy_rules(const fuzzy_rules_options& options);

  std::vector<std::string> objective_names() const override;
  void begin() override;
  void observe(const sim::observation& before, const sim::command& cmd,
               const sim::observation& after) noexcept override;
  episode_score finish() override;
  fitness_function_ptr clone() const override { return std::make_unique<fuzzy_rules>(*this); }

 private:
  std::shared_ptr<const fuzzy::compiled_engine> m_engine;
  fuzzy::compiled_engine::state m_state;
  std::vector<step_feature> m_features;  ///< per input variable, in the system's order
  std::size_t m_output = 0;
  double m_reach_bonus = 0.0;
  double m_close_m = 0.05;
  bool m_skip_jumps = false;                    ///< an input reads a distance change
  std::vector<std::size_t> m_objective_inputs;  ///< first input of each distinct feature
  std::vector<double> m_in, m_out;

  std::uint64_t m_scored = 0;
  std::uint64_t m_reached = 0;
  double m_score_sum = 0.0;
  std::vector<double> m_feature_sums;  ///< per m_objective_inputs entry
};

}  // namespace gnp::fitness

#pragma once
// `ball-pursuit-fuzzy`: ball pursuit scored by a fuzzy rule base, a preset of `fuzzy-rules`
// (fuzzy_rules.hpp) with the same parameters and these defaults:
//
//   file         configs/fuzzy/fitness_pursuit.fll (Takagi-Sugeno, per-step score in [0, 1])
//   inputs       {"abs_ball_angle": "abs_ball_angle_deg", "approach": "ball_approach_mps"}
//   output       "pursuit"
//   reach_bonus  0.5 per ball reached
//   close_m      0.05 (unused by the default inputs)
//
// so score = mean over the scored steps of pursuit(|angle to ball| deg, closing speed m/s)
//          + reach_bonus * balls_reached,
// the step of a reach (or respawn) left out of the mean because the distance jumps there. The
// rule base rewards facing the ball while closing in on it fast; standing still scores at most
// 0.25 per step (facing the ball), moving away 0.
// Objectives: mean_step_score, balls_reached, mean_abs_ball_angle_deg, mean_ball_approach_mps.

#include "fitness/functions/fuzzy_rules.hpp"

namespace gnp::fitness {

inline fuzzy_rules_options ball_pursuit_fuzzy_defaults() {
  fuzzy_rules_options o;
  o.file = "configs/fuzzy/fitness_pursuit.fll";
  o.inputs = {{"abs_ball_angle", "abs_ball_angle_deg"}, {"approach", "ball_approach_mps"}};
  o.output = "pursuit";
  o.reach_bonus = 0.5;
  o.close_m = 0.05;
  return o;
}

}  // namespace gnp::fitness

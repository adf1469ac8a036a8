#include "fitness/functions/ball_pursuit_fuzzy.hpp"

namespace gnp::fitness {

namespace {
[[maybe_unused]] const bool ball_pursuit_fuzzy_registered = [] {
  fitness_function_registry().add(
      fuzzy_rules_entry("ball-pursuit-fuzzy",
                        "fuzzy score of facing and closing in on the ball each step (configs/fuzzy/"
                        "fitness_pursuit.fll), averaged, plus a bonus per ball reached",
                        ball_pursuit_fuzzy_defaults()));
  return true;
}();
}  // namespace

}  // namespace gnp::fitness

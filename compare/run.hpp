#pragma once
// Making a suite: every method-seed of the plan (plan.hpp) made and tested, then the report
// (report.hpp) written.
//
// Per method-seed, in OUT/methods/<name>/seed-<s>/:
//   controller  the registered controller;
//   train       `control::train` of the training config (model.json, curve.csv);
//   evolve      the evolution in run/, started or resumed by `soccer::run_or_resume` (as
//               `gnp run` / `gnp resume` do; an unreadable checkpoint is kept as *.corrupt), its
//               node models cached in OUT/models and saved into run/models; the tested
//               controller is the fittest individual of the newest checkpoint (`gnp-run`).
// The test is the test battery (soccer/test_battery.hpp) with seed s and the scoring problem:
// for the same seed every method meets the same starts and respawns, and an evolved method's
// row is what `gnp eval run/ --top 1` gives on the same scenario and episodes. test.json is
// written last; traces/<scenario>.csv (first seed) hold the first episode of each traced
// scenario; timing.json the seconds of the invocation that finished it.

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>

#include "compare/compare_config.hpp"
#include "evo/gnp_space.hpp"
#include "soccer/test_battery.hpp"

namespace gnp::compare {

struct compare_options {
  std::filesystem::path out;
  int threads = 0;  ///< 0: all cores
  bool quiet = false;
  std::string command;  ///< the command line, for the README
};

/// The test every method-seed of a suite gets: the scoring problem and its battery.
struct suite_test {
  explicit suite_test(const compare_config& config);

  evo::gnp_space space;  ///< only satisfies the problem's constructor (controllers ignore it)
  std::unique_ptr<problem<evo::gnp_genome>> owner;
  const soccer::soccer_problem* scoring = nullptr;
  std::unique_ptr<soccer::test_battery> battery;
};

/// Runs (or resumes) the suite and writes the report. Returns 0, or 128 + the signal number
/// when SIGINT/SIGTERM stopped it (finished method-seeds are kept). Throws input_error for a
/// method config the factories refuse.
int run_compare(const compare_config& config, const compare_options& options, std::ostream& log);

}  // namespace gnp::compare

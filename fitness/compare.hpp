#pragma once
// The experiment suite (`gnp compare`): every method of the project made over the same seeds,
// tested on the same starts, scored by one fitness function, and summarised with 95% confidence
// intervals over the seeds.
//
// Config (JSON, comments allowed; unknown keys refused; errors name the field):
//   description   free text
//   seeds         S (seeds 1..S) or a list of distinct seeds; default 5
//   scoring       {"problem_of": FILE} takes the `problem` of an evolution config (the
//                 flagship's, so "combined fitness" is its fitness function for every method),
//                 or {"problem": {id, params}} inline. Only its world, episode, episodes and
//                 fitness function are used: the test runs every method on its episodes.
//   test          {"scenarios": [...], "episodes": null, "traces": [...]}: the test scenarios
//                 (default test-set, close-to-wall-1..4); episodes per scenario (null: a fixed
//                 scenario's distinct starts, else the scoring problem's episodes); the
//                 scenarios whose first episode is traced for the first seed (default
//                 close-to-wall-1..4)
//   overrides     {"train": patch, "evolve": patch}: JSON merge patches (RFC 7386) applied to
//                 every training and evolution config, e.g. {"train": {"curve_window": 50}} so
//                 every learning curve has 50-step windows (the figures' 500-step curves are
//                 sums of them), {"evolve": {"checkpoint": {"keep_last": 1, "keep_every": 0}}}
//                 to keep a report small
//   methods       [{name, label, kind, controller | config, features}, ...]:
//                   name      folder name under methods/ ([A-Za-z0-9._-], unique)
//                   label     for tables (default: the name)
//                   kind      "controller": a registered controller, id or {id, params};
//                             "train": a `gnp train` config file, trained per seed;
//                             "evolve": a `gnp run` config file (gnp genome, soccer problem),
//                             evolved per seed
//                   features  {multi_behaviour, calibration, online_learning, trained_nodes,
//                             extra_stage}: short texts for the feature table
//   quick         the --quick profile, overrides that shrink every budget:
//                   train        merge patch applied to each training config (after overrides)
//                   evolve       merge patch applied to each evolution config; when it changes
//                                population_size, the `vary` make-up is scaled to it
//                   node_training_steps   `steps` of every inline training config (`trained`
//                                controllers, e.g. the flagship's Fuzzy-RL nodes)
//                   scoring      merge patch applied to the scoring problem
//                   test_episodes  episodes per test scenario
//
// Per method and seed s: the seed replaces the config's `seed` (a training config's too; the
// inline node training configs of an evolution config keep theirs, so every seed shares the same
// trained nodes), the config's `after_run` steps are dropped, and the test runs the trained
// controller, the fittest individual of the last generation (testing mode) or the controller on
// every test scenario with eval_context {s, 0, 0, tag("compare.test")}: every method meets the
// same starts and respawns for the same seed.
//
// Output, in OUT/:
//   methods/<name>/seed-<s>/   inputs.json (what made it), run/ (evolve: the run directory),
//                              model.json and curve.csv (train), traces/<scenario>.csv (first
//                              seed), timing.json (seconds), and test.json, written last: a
//                              method-seed with a test.json made from the same inputs is not
//                              redone; an evolution interrupted before it resumes from its
//                              newest checkpoint
//   models/                    trained node models shared by the evolution runs
//   summary.csv, summary.json  per method and scope ("all" pooled, then each scenario): each
//                              metric's mean and 95% CI half-width over the seeds (the JSON
//                              also n, sd, low, high and the per-seed values); deterministic
//                              (the same config and seeds give the same bytes at any thread
//                              count)
//   timing.csv                 seconds per method: the only non-deterministic numbers
//   README.md                  the tables, the feature table and the figure list

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/statistics.hpp"

namespace gnp::fitness {

enum class method_kind { controller, train, evolve };

struct compare_method {
  std::string name;
  std::string label;
  method_kind kind = method_kind::controller;
  nlohmann::json controller;     ///< kind controller: the resolved controller reference
  std::filesystem::path config;  ///< kind train or evolve: the config file
  nlohmann::json features;       ///< the five feature texts (empty strings where not given)
};

struct compare_config {
  std::string description;
  std::vector<std::uint64_t> seeds;
  nlohmann::json scoring_problem;         ///< resolved {id, params} of the soccer problem
  std::string scoring_source;             ///< the file it came from, or "inline"
  std::vector<nlohmann::json> scenarios;  ///< resolved scenario references
  nlohmann::json test_episodes;           ///< null or an integer >= 1
  std::vector<std::string> traces;        ///< scenario ids traced for the first seed
  nlohmann::json overrides;               ///< resolved {train, evolve} merge patches
  std::vector<compare_method> methods;
  nlohmann::json quick;  ///< resolved quick profile
  bool quick_applied = false;

  /// Validates and resolves a config document; `where` (the file) prefixes every error, e.g.
  /// `configs/compare.json: methods[2].kind: unknown method kind 'x' (known: controller, train,
  /// evolve)`. Method config files must exist; training configs are checked in full.
  static compare_config from_json(const nlohmann::json& j, const std::string& where);
  /// The config with the quick profile applied to the scoring and the test.
  compare_config with_quick() const;
  /// Seeds 1..count; throws input_error naming `--seeds` for count < 1.
  void set_seed_count(long long count);
};

/// The quick profile's patches applied to an evolution config (raw, before resolving).
nlohmann::json apply_quick_evolve(nlohmann::json config, const nlohmann::json& quick);
/// The quick profile's patch applied to a training config.
nlohmann::json apply_quick_train(nlohmann::json config, const nlohmann::json& quick);

/// One column of the summary: a per method-seed value and how it is named and documented.
struct compare_metric {
  const char* name;  ///< column stem, e.g. "balls_per_minute"
  const char* label;
  const char* unit;
};
/// The measured columns, in table order (cost columns last).
const std::vector<compare_metric>& compare_metrics();

/// Everything measured for one method and seed, as read back from its test.json.
struct seed_result {
  std::uint64_t seed = 0;
  /// Per scope ("all", then the scenario ids): metric name -> value (NaN where undefined).
  std::vector<std::pair<std::string, std::vector<double>>> scopes;
  double seconds = 0.0;
};

struct compare_options {
  std::filesystem::path out;
  int threads = 0;  ///< 0: all cores
  bool quiet = false;
  std::string command;  ///< the command line, for the README
};

/// Runs (or resumes) the suite and writes the report. Returns 0, or 128 + the signal number
/// when SIGINT/SIGTERM stopped it (finished method-seeds are kept). Throws input_error for a
/// method config the factories refuse.
int run_compare(const compare_config& config, const compare_options& options, std::ostream& log);

/// Metric values of one scope of a test.json document (the order of compare_metrics()).
std::vector<double> scope_values(const nlohmann::json& scope, const nlohmann::json& cost);

/// summary.csv for per-method seed results (methods in config order).
std::string summary_csv(const compare_config& config,
                        const std::vector<std::vector<seed_result>>& results);

}  // namespace gnp::fitness

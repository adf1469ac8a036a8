#pragma once
// The config of the experiment suite (`gnp compare`, docs/compare.md), parsed and validated
// through schemas (core/schema.hpp): unknown keys refused, every error naming its field, e.g.
// `configs/compare.json: methods[2].kind: must be one of controller, train, evolve, got "x"`.
//
//   description   free text
//   seeds         S (seeds 1..S) or a list of distinct seeds; default 10
//   scoring       {"problem_of": FILE} takes the `problem` of an evolution config (the
//                 flagship's, so "combined fitness" is its fitness function for every method),
//                 or {"problem": {id, params}} inline. Its world, episode options, episodes and
//                 fitness function score the test of every method.
//   test          {"scenarios": [...], "episodes": null, "traces": [...]}: the test scenarios
//                 (default test-set, close-to-wall-1..4); episodes per scenario (null: the test
//                 battery's rule, soccer/test_battery.hpp); the scenarios whose first episode is
//                 traced for the first seed (default close-to-wall-1..4)
//   overrides     {"train": patch, "evolve": patch}: JSON merge patches (RFC 7386) applied to
//                 every training and evolution config
//   methods       [{name, label, kind, controller | config, features}, ...]:
//                   name      folder name under methods/ ([A-Za-z0-9._-], unique)
//                   label     for tables (default: the name)
//                   kind      "controller": a registered controller, id or {id, params};
//                             "train": a `gnp train` config file, trained per seed;
//                             "evolve": a `gnp run` config file (gnp genome, soccer problem),
//                             evolved per seed
//                   features  {multi_behaviour, calibration, online_learning, trained_nodes,
//                             extra_stage}: short texts for the feature table
//   reference     the method every other one is tested against (significance.hpp); "" : none
//   pairs         [[a, b], ...]: further pairs of methods to test against each other
//   quick         the --quick profile, merge patches that shrink every budget:
//                   train          applied to each training config (after the overrides)
//                   evolve         applied to each evolution config (after the overrides)
//                   node_training  applied to every inline training config of an evolution
//                                  config's trained nodes (soccer/trained_nodes.hpp)
//                   scoring        applied to the scoring problem
//                   test_episodes  episodes per test scenario (null: unchanged)

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace gnp::compare {

enum class method_kind { controller, train, evolve };

/// "controller", "train" or "evolve".
std::string kind_name(method_kind k);

struct compare_method {
  std::string name;
  std::string label;
  method_kind kind = method_kind::controller;
  nlohmann::json controller;     ///< kind controller: the resolved controller reference
  std::filesystem::path config;  ///< kind train or evolve: the config file
  nlohmann::json features;       ///< the five feature texts (empty strings where not given)
};

/// The keys of `compare_method::features`, in table order.
const std::vector<std::string>& feature_keys();

struct compare_config {
  std::string description;
  std::vector<std::uint64_t> seeds;
  nlohmann::json scoring_problem;         ///< resolved {id, params} of the soccer problem
  std::string scoring_source;             ///< the file it came from, or "inline"
  std::vector<nlohmann::json> scenarios;  ///< resolved scenario references
  std::optional<std::size_t> test_episodes;
  std::vector<std::string> traces;  ///< scenario ids traced for the first seed
  nlohmann::json overrides;         ///< resolved {train, evolve} merge patches
  std::vector<compare_method> methods;
  std::string reference;  ///< a method name, or empty
  std::vector<std::pair<std::string, std::string>> pairs;
  nlohmann::json quick;  ///< resolved quick profile
  bool quick_applied = false;

  /// Validates and resolves a config document; `where` (the file) prefixes every error. Method
  /// config files must exist; training configs are checked in full.
  static compare_config from_json(const nlohmann::json& j, const std::string& where);
  /// The config with the quick profile applied to the scoring and the test.
  compare_config with_quick() const;
  /// Seeds 1..count; throws input_error naming `--seeds` for count < 1.
  void set_seed_count(long long count);
  /// The index of the method `name`; throws std::out_of_range when there is none.
  std::size_t method_index(const std::string& name) const;
};

}  // namespace gnp::compare

#pragma once
// Training the learning controllers (RL with fuzzified input, Fuzzy-RL) on the simulator, as a
// library: `gnp train` is a thin wrapper, and the flagship pipeline trains node models
// in-process with the same calls.
//
//   const auto cfg = gnp::control::train_config::from_json(gnp::read_json_file("t.json"));
//   gnp::control::train_result r = gnp::control::train(cfg, cfg.seed);
//   r.controller->act(obs);                  // the trained controller, greedy
//   gnp::write_file_atomic("m.json", gnp::dump_pretty(r.model));
//
// Config (JSON; every key optional, unknown keys refused, errors name the field):
//   controller      learning controller, id or {id, params}: "fuzzy-rl" (default),
//                   "rl-fuzzified", "fuzzy-rl-avoid", "fuzzy-rl-multi"; its `mode` and
//                   `learner` parameters are set by the trainer
//   reward          reward id or {id, params} (reward.hpp); default "pursuit"
//   scenario        scenario id or {id, params}; default "random"
//   world           world definition (sim/world.hpp); default the FIRA field
//   episode         episode options (sim/episode.hpp); default {"steps": 1200}
//   steps           total training steps (>= 1), run as episodes of episode.steps (fewer when
//                   an episode ends on a reach; the last one cut to fit); default 120000
//   seed            run seed (>= 0); default 1
//   alpha gamma lambda initial_q     learner parameters (rl/learner_params.hpp)
//   policy          "epsilon_greedy" (default) or "softmax"
//   epsilon         exploration schedule (rl/epsilon_schedule.hpp): epsilon, or the softmax
//                   temperature; default {"kind": "linear", "start": 0.2, "end": 0.01,
//                   "steps": 100000}
//   epsilon_decay_per  "step" (default) or "episode": what the schedule counts
//   curve_window    steps per learning-curve window (>= 1); default 50
//   selection       best of several training runs (absent or null: one run):
//                   {"candidates": K (>= 1), "episodes": N (>= 1, default 12), "reward": R,
//                   "scenario": S}, R and S null by default (the training's), S a scenario or
//                   a list of them (N episodes on each). K runs train from seeds derived from
//                   the run seed (the first is the run seed itself); each greedy result runs
//                   the validation episodes, with episode options as in training, on starts of
//                   a stream keyed by the run seed alone (the same for every candidate,
//                   disjoint from the training episodes); the one with the highest mean return
//                   of R is kept (ties: the earliest). R can price what the training reward
//                   trades away (a contact, say) higher, and S can ask for situations the
//                   training scenario seldom makes. Which scenario that is decides what a result
//                   shows: a validation on a test scenario's family selects for that test.
//
// A run: episode e (0-based) runs with the run seed, episode index e, one controller instance
// that keeps learning across episodes and one reward instance. Everything random derives from
// the seed, so the same config and seed give the same model and curve bytes on any thread.
// `train_runs` trains R runs with seeds seed, seed + 1, ..., seed + R - 1 in parallel.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/schema.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/world.hpp"

namespace gnp::control {

struct train_config {
  nlohmann::json controller;  ///< resolved plug-in reference, mode "learning", learner set
  nlohmann::json reward;      ///< resolved reward reference
  nlohmann::json scenario;    ///< resolved scenario reference
  sim::world_def world;
  sim::episode_options episode;
  std::uint64_t steps = 120000;
  std::uint64_t seed = 1;
  std::uint64_t curve_window = 50;
  std::uint64_t candidates = 1;                      ///< selection.candidates (1: no selection)
  std::uint64_t validation_episodes = 0;             ///< selection.episodes
  nlohmann::json validation_reward;                  ///< selection.reward, else `reward`
  std::vector<nlohmann::json> validation_scenarios;  ///< selection.scenario, else {`scenario`}
  nlohmann::json resolved;  ///< the whole config with every default filled in

  /// The config schema (see above), for `gnp list` and validation.
  static const gnp::schema& schema();
  /// Validates and resolves; throws `gnp::input_error` naming `path.field` (e.g. `alpha: must
  /// be in (0, 1], got 0`, `controller.id: 'flc-pursuit' is not a learning controller`).
  static train_config from_json(const nlohmann::json& j, const std::string& path = "");
};

/// Per-window learning curve of one run: window k covers training steps
/// [k * window_steps, (k + 1) * window_steps), across episode boundaries; full windows only.
struct learning_curve {
  std::uint64_t window_steps = 0;
  std::vector<double> mean_abs_ball_angle_deg;     ///< mean |ball angle| after each step, degrees
  std::vector<std::uint64_t> close_to_wall_steps;  ///< steps ending closer than close_wall_m
  std::vector<std::uint64_t> balls_reached;
};

struct train_result {
  std::uint64_t seed = 0;         ///< the run seed
  std::uint64_t chosen_seed = 0;  ///< the seed of the kept candidate (`seed` without selection)
  std::uint64_t steps = 0;
  std::uint64_t episodes = 0;
  learning_curve curve;
  /// The model document (model.hpp): the controller in greedy mode, its learned state and a
  /// `training` section (config, seed, steps, episodes, curve summary).
  nlohmann::json model;
  /// The trained controller rebuilt from `model`, ready to evaluate (greedy).
  sim::controller_ptr controller;
};

/// Trains one run with `seed` (with `selection`, its candidates and keeps the best). Throws
/// `gnp::input_error` for a config the factories refuse.
train_result train(const train_config& config, std::uint64_t seed);

/// `runs` (>= 1) independent runs with seeds config.seed + r, on `threads` threads (<= 0: all
/// cores), in run order. Results do not depend on the thread count.
std::vector<train_result> train_runs(const train_config& config, std::size_t runs, int threads);

/// Means over the first and the last quarter of a curve's windows (at least one window each):
/// {"first_quarter": {...}, "last_quarter": {...}} with mean_abs_ball_angle_deg,
/// close_to_wall_steps and balls_reached per window; null without windows.
nlohmann::json curve_summary(const learning_curve& c);

/// The learning curves as CSV, one row per window, `step` being the window's last step + 1.
/// One run: step,mean_abs_ball_angle_deg,close_to_wall_steps,balls_reached. Several runs: for
/// each of the three, its mean, sample standard deviation, minimum and maximum over the runs
/// (`..._mean,..._sd,..._min,..._max`). Numbers round-trip (format_double).
std::string curve_csv(const std::vector<train_result>& runs);

}  // namespace gnp::control

#pragma once
// The controller interface: whatever drives the robot, from a fixed rule table to an evolving
// GNP program with online learning.
//
// The episode runner calls, for one episode:
//
//   reset(context)                                  once, before the first step
//   repeat: cmd = act(obs); <simulate one step>; if learns(): learn(next_obs, reward)
//   end_episode(last_obs)                           once, after the last step
//
// A controller instance is used by one thread at a time. Parallel evaluation gives each task its
// own instance through `clone()`, which must return an independent deep copy (learned tables
// included), so two clones driven by the same inputs produce the same commands.
//
// Controllers register by string id with a parameter schema:
//
//   [[maybe_unused]] const bool registered = [] {
//     gnp::sim::controller_registry().add(
//         {"pursue", "proportional steering towards the ball", schema,
//          [](const nlohmann::json& params) -> std::unique_ptr<gnp::sim::controller> {...}});
//     return true;
//   }();
//
// and are built with `controller_registry().create(spec, "controller")` where spec is an id or
// {"id": ..., "params": {...}}.

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/model_source.hpp"
#include "core/registry.hpp"
#include "sim/command.hpp"
#include "sim/observation.hpp"

namespace gnp::sim {

/// What a controller may know about the episode it is about to drive.
struct episode_context {
  std::uint64_t seed = 0;           ///< the run seed; derive streams with episode_index and a tag
  std::uint64_t episode_index = 0;  ///< the episode's index within its batch
  std::uint64_t max_steps = 0;      ///< control steps the episode lasts at most
  double dt_s = 1.0 / 60.0;         ///< control step
  double wheel_speed_limit_mps = 1.0;
  double wheel_separation_m = 0.075;
  double field_width_m = 1.50;
  double field_height_m = 1.30;
};

class controller {
 public:
  virtual ~controller() = default;

  /// Prepares for a new episode: clears per-episode state (a GNP program's current node, the
  /// previous state of a learner) and seeds any randomness from the context, e.g.
  /// `gnp::rng::stream(ctx.seed, {ctx.episode_index, gnp::tag("controller")})`. Learned tables
  /// persist across episodes.
  virtual void reset(const episode_context& ctx) = 0;

  /// The command for the step starting at `obs`.
  virtual command act(const observation& obs) = 0;

  /// True if the controller wants `learn` calls; asked once per episode, after `reset`.
  virtual bool learns() const { return false; }

  /// Online learning hook, called after each step when `learns()`: `next` is the observation the
  /// last command led to (its `events` say what happened, `events.episode_end` marks the last
  /// step) and `reward` comes from the episode's reward function (0 when it has none).
  virtual void learn(const observation& next, double reward) {
    (void)next;
    (void)reward;
  }

  /// Called once after the last step of an episode, learner or not.
  virtual void end_episode(const observation& last) { (void)last; }

  /// An independent deep copy, for use by another thread.
  virtual std::unique_ptr<controller> clone() const = 0;

  /// Gets the trained models the controller drives (the `trained` id, a GNP program's trained
  /// nodes) from `models`, before its first episode; whoever builds a controller to run it binds
  /// it once. Clones of a bound controller are bound. Controllers without models ignore it.
  virtual void bind_models(model_source& models) { (void)models; }

  /// What the last `act` chose, in words, for traces and replays: the strongest fired rule of a
  /// fuzzy controller, the chosen action of a learner. Empty when the controller has nothing to
  /// add to its command (the default). Called after `act`, never by evaluation, so it may be
  /// slow and allocate.
  virtual std::string describe_last_action() const { return {}; }

  /// The learned state (Q-tables, trained weights) as JSON; null for a controller that learns
  /// nothing.
  virtual nlohmann::json to_json() const { return nullptr; }

  /// Restores a state written by `to_json`; throws `gnp::input_error` naming the bad field. The
  /// default accepts only null.
  virtual void from_json(const nlohmann::json& state) {
    if (!state.is_null()) throw gnp::input_error("state", "this controller has no learned state");
  }

 protected:
  controller() = default;
  controller(const controller&) = default;
  controller& operator=(const controller&) = default;
};

using controller_ptr = std::unique_ptr<controller>;

/// Every controller, by id. Factories receive their resolved parameters.
inline gnp::registry<controller_ptr>& controller_registry() {
  static gnp::registry<controller_ptr> r("controller");
  return r;
}

}  // namespace gnp::sim

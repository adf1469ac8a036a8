#pragma once
// The episode runner: a world, a scenario and a controller, stepped for N control steps while the
// metrics stream.
//
// One episode (seed s, index i):
//   start = scenario.start(s, i); world.reset(start); obs = sense();
//   controller.reset({s, i, ...}); learns = controller.learns();
//   repeat up to `steps` times:
//     cmd = controller.act(obs); world.step(to_wheel_speeds(cmd));
//     reached = the ball centre is within `reach_distance_m` of the reach point;
//     on a reach: respawn the ball (from rng::stream(s, {i, tag("respawn")})) or end the episode;
//     obs = sense() with the step's events; metrics.add(obs);
//     hooks: trace, reward -> controller.learn(obs, reward) if learns, observer.
//   controller.end_episode(obs)
//
// "Reaching" the ball: with `reach_point` front (the default) the distance from the middle of
// the robot's front face to the ball centre is at most `reach_distance_m` (default 0.04 m: the
// ball touching the front face anywhere but its outer few millimetres); with `reach_point` centre
// the distance is measured from the robot centre (a sensible value is about 0.07 m).
//
// An episode_runner owns its world and buffers and allocates nothing per step; use one per
// thread. `run_episodes` runs a batch in parallel, one controller clone per task.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/schema.hpp"
#include "sim/controller.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"
#include "sim/trace.hpp"
#include "sim/world.hpp"

namespace gnp::sim {

enum class reach_action { respawn, end };
enum class reach_point { front, centre };

/// Upper limits of what one request may ask for, so that a typo such as 1e12 steps is refused
/// where it enters instead of failing to allocate: 10^7 control steps per episode (46 hours of
/// simulated time at 60 Hz) and 10^6 episodes per command or evaluation.
inline constexpr long long max_episode_steps = 10'000'000;
inline constexpr long long max_episodes = 1'000'000;

struct episode_options {
  std::uint64_t steps = 3600;  ///< control steps (3600 = one minute at 60 Hz)
  reach_action on_reach = reach_action::respawn;
  reach_point reach_from = reach_point::front;
  double reach_distance_m = 0.04;
  metrics_options metrics;
};

/// Parameters of an episode: steps, on_reach ("respawn" | "end"), reach_point ("front" |
/// "centre"), reach_distance_m, windows (array of window lengths), close_wall_m.
const gnp::schema& episode_schema();
/// Validated options from JSON (null: the defaults); errors carry `path`.
episode_options episode_options_from_json(const nlohmann::json& j,
                                          const std::string& path = "episode");
nlohmann::json to_json(const episode_options& o);

/// Gives a learning controller its reward after each step.
class reward_function {
 public:
  virtual ~reward_function() = default;
  /// The reward for `cmd` given at `before`, which led to `after` (its events included).
  virtual double reward(const observation& before, const command& cmd,
                        const observation& after) = 0;
};

/// Sees every step, e.g. a fitness function that scores the episode as it runs.
class step_observer {
 public:
  virtual ~step_observer() = default;
  virtual void on_step(const observation& before, const command& cmd, const observation& after) = 0;
};

/// Optional per-episode hooks; pointers are not owned and may be null.
struct episode_hooks {
  reward_function* reward = nullptr;
  step_observer* observer = nullptr;
  trace_writer* trace = nullptr;
};

class episode_runner {
 public:
  /// Throws `gnp::input_error` for an invalid world.
  episode_runner(const world_def& world, episode_options options);

  /// Runs episode `episode_index` of a run seeded with `seed`.
  episode_metrics run(const scenario& sc, controller& ctrl, std::uint64_t seed,
                      std::uint64_t episode_index, const episode_hooks& hooks = {});

  const gnp::sim::world& world() const noexcept { return m_world; }
  const episode_options& options() const noexcept { return m_options; }

 private:
  bool reached() const noexcept;

  gnp::sim::world m_world;
  episode_options m_options;
  metrics_accumulator m_metrics;
};

/// Runs episodes first .. first + count - 1 (seed `seed`), each with its own clone of
/// `prototype`, in parallel on `threads` threads (0: all cores) in a tbb::task_arena. Results are
/// in episode order and identical at any thread count.
std::vector<episode_metrics> run_episodes(const world_def& world, const episode_options& options,
                                          const scenario& sc, const controller& prototype,
                                          std::uint64_t seed, std::uint64_t first,
                                          std::uint64_t count, int threads = 0);

}  // namespace gnp::sim

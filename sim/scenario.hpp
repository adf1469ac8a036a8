#pragma once
// Scenarios: where the robot and the ball start an episode, and where the ball respawns after the
// robot reaches it.
//
// A scenario is built for one world (it needs the field's size) and is immutable afterwards, so
// one instance serves every thread. Starts are seeded: episode `i` of a run with seed `s` starts
// from `gnp::rng::stream(s, {i, gnp::tag("scenario")})`, whatever thread runs it and whatever ran
// before. Respawns draw from a stream the episode runner owns
// (`gnp::rng::stream(s, {i, gnp::tag("respawn")})`).
//
// Registered scenarios (parameters in `gnp list`): `random`, `near-wall`, `close-to-wall-1` ..
// `close-to-wall-4`, `centre`, `test-set` (a fixed held-out list of starts), `fixed` (one given
// start, as read from a start file), `mixed` (starts and respawns drawn from several of
// these by weight) and `in-turn` (each episode wholly from one of several, in turn).

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/registry.hpp"
#include "core/rng.hpp"
#include "sim/ball.hpp"
#include "sim/robot.hpp"
#include "sim/world.hpp"

namespace gnp::sim {

struct start_state {
  robot_state robot;  ///< at rest
  ball_state ball;
};

class scenario {
 public:
  virtual ~scenario() = default;

  /// The start of episode `episode_index` in a run seeded with `seed`. Deterministic and safe to
  /// call from several threads at once.
  virtual start_state start(std::uint64_t seed, std::uint64_t episode_index) const = 0;

  /// A new ball (at rest) after a reach, with the robot at `robot`, drawing from `r`.
  virtual ball_state respawn(gnp::rng& r, const robot_state& robot) const = 0;

  /// The scenario that makes episode `episode_index` of a run seeded with `seed`, its start and
  /// its respawns: itself, or for a scenario made of parts taken per episode (`in-turn`), that
  /// episode's part. The episode runner asks it once per episode, since a respawn alone does not
  /// know its episode.
  virtual const scenario& for_episode(std::uint64_t /*seed*/,
                                      std::uint64_t /*episode_index*/) const {
    return *this;
  }

  /// How many distinct starts the scenario has (`test-set`: its size), or 0 when every episode
  /// index gives a new seeded start.
  virtual std::uint64_t distinct_starts() const { return 0; }
};

using scenario_ptr = std::unique_ptr<scenario>;

/// Every scenario, by id; factories receive their resolved parameters and the world.
inline gnp::registry<scenario_ptr, const world_def&>& scenario_registry() {
  static gnp::registry<scenario_ptr, const world_def&> r("scenario");
  return r;
}

/// Checks that a start fits the world: finite numbers, robot square (at its heading) and ball
/// inside the field, not overlapping each other. Throws `gnp::input_error` at `path.robot.x_m`,
/// `path.ball` and so on.
void validate_start(const start_state& s, const world_def& world, const std::string& path);

/// A start from JSON:
///   {"robot": {"x_m": 0.4, "y_m": 0.65, "heading_deg": 0},
///    "ball": {"x_m": 1.1, "y_m": 0.65, "vx_mps": 0, "vy_mps": 0}}
/// (heading_deg defaults to 0, the ball's velocity to 0), validated with `validate_start`.
start_state start_from_json(const nlohmann::json& j, const world_def& world,
                            const std::string& path);
nlohmann::json to_json(const start_state& s);

/// A start read from a JSON file; errors name the file and the field
/// (`starts/a.json: robot.x_m: ...`); a missing or unparsable file is an input error too.
start_state load_start_file(const std::string& file, const world_def& world);

}  // namespace gnp::sim

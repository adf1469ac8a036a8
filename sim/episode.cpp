#include "sim/episode.hpp"

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/rng.hpp"

namespace gnp::sim {

const gnp::schema& episode_schema() {
  static const gnp::schema s = [] {
    const episode_options d;
    gnp::schema out;
    out.integer("steps", static_cast<long long>(d.steps), 1, static_cast<double>(max_episode_steps),
                "control steps per episode")
        .string("on_reach", "respawn", {"respawn", "end"},
                "after reaching the ball: respawn it (continuous pursuit) or end the episode")
        .string("reach_point", "front", {"front", "centre"},
                "where reach distances are measured from: the middle of the front face or the "
                "robot centre")
        .number("reach_distance_m", d.reach_distance_m, 0.0, {},
                "the ball is reached when its centre is this close to the reach point, m")
        .add({"windows",
              gnp::param_type::array,
              nlohmann::json(d.metrics.windows),
              {},
              {},
              {},
              "window lengths (steps) of the mean |ball angle| series"})
        .number("close_wall_m", d.metrics.close_wall_m, 0.0, {},
                "a step ends close to a wall when the robot body is nearer than this, m");
    return out;
  }();
  return s;
}

episode_options episode_options_from_json(const nlohmann::json& j, const std::string& path) {
  const nlohmann::json r = episode_schema().resolve(j, path);
  episode_options o;
  o.steps = static_cast<std::uint64_t>(r.at("steps").get<long long>());
  o.on_reach = r.at("on_reach") == "end" ? reach_action::end : reach_action::respawn;
  o.reach_from = r.at("reach_point") == "centre" ? reach_point::centre : reach_point::front;
  o.reach_distance_m = r.at("reach_distance_m").get<double>();
  o.metrics.close_wall_m = r.at("close_wall_m").get<double>();
  o.metrics.windows.clear();
  const auto& windows = r.at("windows");
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const auto& w = windows[i];
    if (!w.is_number_integer() || w.get<long long>() < 1)
      throw input_error(join_path(join_path(path, "windows"), i),
                        "must be an integer >= 1, got " + w.dump());
    o.metrics.windows.push_back(static_cast<std::uint64_t>(w.get<long long>()));
  }
  return o;
}

nlohmann::json to_json(const episode_options& o) {
  return {{"steps", o.steps},
          {"on_reach", o.on_reach == reach_action::end ? "end" : "respawn"},
          {"reach_point", o.reach_from == reach_point::centre ? "centre" : "front"},
          {"reach_distance_m", o.reach_distance_m},
          {"windows", o.metrics.windows},
          {"close_wall_m", o.metrics.close_wall_m}};
}

episode_runner::episode_runner(const world_def& world, episode_options options)
    : m_world(world), m_options(std::move(options)), m_metrics(m_options.metrics) {}

bool episode_runner::reached() const noexcept {
  const robot_state& r = m_world.robot();
  const ball_state& b = m_world.ball();
  double px = r.x_m;
  double py = r.y_m;
  if (m_options.reach_from == reach_point::front) {
    const double half = 0.5 * m_world.def().robot_size_m;
    px += half * r.heading_cos;
    py += half * r.heading_sin;
  }
  const double dx = b.x_m - px;
  const double dy = b.y_m - py;
  return dx * dx + dy * dy <= m_options.reach_distance_m * m_options.reach_distance_m;
}

episode_metrics episode_runner::run(const scenario& given, controller& ctrl, std::uint64_t seed,
                                    std::uint64_t episode_index, const episode_hooks& hooks) {
  const world_def& def = m_world.def();
  const scenario& sc = given.for_episode(seed, episode_index);
  const start_state start = sc.start(seed, episode_index);
  m_world.reset(start.robot, start.ball);
  gnp::rng respawn_rng = gnp::rng::stream(seed, {episode_index, gnp::tag("respawn")});

  // Two observations, swapped each step, so hooks see before and after without copies.
  observation buffers[2];
  observation* obs = &buffers[0];
  observation* next = &buffers[1];
  m_world.sense(*obs);

  episode_context ctx;
  ctx.seed = seed;
  ctx.episode_index = episode_index;
  ctx.max_steps = m_options.steps;
  ctx.dt_s = def.dt_s;
  ctx.wheel_speed_limit_mps = def.wheel_speed_limit_mps;
  ctx.wheel_separation_m = def.wheel_separation_m;
  ctx.field_width_m = def.field_width_m;
  ctx.field_height_m = def.field_height_m;
  ctrl.reset(ctx);
  const bool learns = ctrl.learns();

  m_metrics.begin(episode_index, m_options.steps, def.dt_s);
  if (hooks.trace != nullptr) hooks.trace->start(episode_index, *obs);

  const bool end_on_reach = m_options.on_reach == reach_action::end;
  const wheel_converter convert(def.wheel_separation_m, def.wheel_speed_limit_mps, def.dt_s);
  for (std::uint64_t step = 1; step <= m_options.steps; ++step) {
    const command cmd = ctrl.act(*obs);
    const wheel_speeds target = convert(cmd);
    step_events ev = m_world.step(target);
    bool end = step == m_options.steps;
    if (reached()) {
      ev.ball_reached = true;
      if (end_on_reach) {
        end = true;
      } else {
        m_world.set_ball(sc.respawn(respawn_rng, m_world.robot()));
        ev.ball_respawned = true;
      }
    }
    ev.episode_end = end;
    m_world.sense(*next);
    next->step = step;
    next->time_s = static_cast<double>(step) * def.dt_s;
    next->events = ev;
    m_metrics.add(*next);
    if (hooks.trace != nullptr) hooks.trace->record(episode_index, cmd, target, *next);
    if (learns)
      ctrl.learn(*next, hooks.reward != nullptr ? hooks.reward->reward(*obs, cmd, *next) : 0.0);
    if (hooks.observer != nullptr) hooks.observer->on_step(*obs, cmd, *next);
    std::swap(obs, next);
    if (end) break;
  }
  ctrl.end_episode(*obs);
  return m_metrics.finish(m_world.robot(), m_world.ball());
}

std::vector<episode_metrics> run_episodes(const world_def& world, const episode_options& options,
                                          const scenario& sc, const controller& prototype,
                                          std::uint64_t seed, std::uint64_t first,
                                          std::uint64_t count, int threads) {
  validate(world, "world");
  std::vector<episode_metrics> out(count);
  // The framework's executor: a tbb::task_arena of `threads` threads, each slot written by one
  // task only.
  gnp::parallel_executor executor(threads);
  executor.for_each(static_cast<std::size_t>(count), [&](std::size_t i) {
    episode_runner runner(world, options);
    const controller_ptr ctrl = prototype.clone();
    out[i] = runner.run(sc, *ctrl, seed, first + i);
  });
  return out;
}

}  // namespace gnp::sim

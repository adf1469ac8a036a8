#include "sim/episode.hpp"

#include <atomic>
#include <cstring>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "core/error.hpp"
#include "sim/controllers/pursue.hpp"

namespace gnp::sim {
namespace {

controller_ptr make_controller(const nlohmann::json& spec) {
  return controller_registry().create(spec, "controller");
}
scenario_ptr make_scenario(const nlohmann::json& spec) {
  return scenario_registry().create(spec, "scenario", world_def{});
}

episode_options steps(std::uint64_t n) {
  episode_options o;
  o.steps = n;
  return o;
}

TEST(Episode, PursueReachesBallsAndIdleReachesNone) {
  episode_runner runner(world_def{}, steps(3600));
  const scenario_ptr sc = make_scenario("random");
  const controller_ptr pursue = make_controller("pursue");
  const controller_ptr idle = make_controller("idle");
  const episode_metrics p = runner.run(*sc, *pursue, 1, 0);
  const episode_metrics i = runner.run(*sc, *idle, 1, 0);
  EXPECT_EQ(p.steps, 3600u);
  EXPECT_NEAR(p.time_s, 60.0, 1e-9);
  EXPECT_GE(p.balls_reached, 10u);
  EXPECT_GT(p.mean_time_to_reach_s(), 0.1);
  EXPECT_LT(p.mean_time_to_reach_s(), 6.0);
  EXPECT_LT(p.mean_abs_ball_angle_deg(), i.mean_abs_ball_angle_deg());
  EXPECT_GT(p.distance_m, 10.0);
  EXPECT_NEAR(p.mean_speed_mps(), p.distance_m / 60.0, 1e-12);
  EXPECT_EQ(i.balls_reached, 0u);
  EXPECT_TRUE(std::isnan(i.mean_time_to_reach_s()));
  EXPECT_EQ(i.distance_m, 0.0);
  EXPECT_EQ(i.reversals, 0u);
  EXPECT_EQ(i.wall_contacts, 0u);
  // Windows: 3600 / 50 = 72 and 3600 / 500 = 7 full windows.
  ASSERT_EQ(p.windows.size(), 2u);
  EXPECT_EQ(p.windows[0].mean_abs_ball_angle_deg.size(), 72u);
  EXPECT_EQ(p.windows[1].mean_abs_ball_angle_deg.size(), 7u);
  // An idle robot sees the ball at a constant angle.
  EXPECT_NEAR(i.windows[0].mean_abs_ball_angle_deg[10], i.mean_abs_ball_angle_deg(), 1e-9);
}

TEST(Episode, EndOnReachStopsTheEpisode) {
  episode_options o = steps(3600);
  o.on_reach = reach_action::end;
  episode_runner runner(world_def{}, o);
  const scenario_ptr sc = make_scenario("random");
  const controller_ptr c = make_controller("pursue");
  const episode_metrics m = runner.run(*sc, *c, 4, 2);
  EXPECT_EQ(m.balls_reached, 1u);
  EXPECT_LT(m.steps, 3600u);
  EXPECT_NEAR(m.mean_time_to_reach_s(), m.time_s, 1e-12);
  // At the end the ball is within reach of the robot's front.
  const double fx = m.final_robot.x_m + 0.0375 * m.final_robot.heading_cos;
  const double fy = m.final_robot.y_m + 0.0375 * m.final_robot.heading_sin;
  EXPECT_LE(std::hypot(m.final_ball.x_m - fx, m.final_ball.y_m - fy), 0.04);
}

TEST(Episode, OptionsFromJson) {
  const episode_options o = episode_options_from_json(
      {{"steps", 100}, {"on_reach", "end"}, {"reach_point", "centre"}, {"windows", {10}}});
  EXPECT_EQ(o.steps, 100u);
  EXPECT_EQ(o.on_reach, reach_action::end);
  EXPECT_EQ(o.reach_from, reach_point::centre);
  EXPECT_EQ(o.metrics.windows, std::vector<std::uint64_t>{10});
  EXPECT_EQ(to_json(episode_options_from_json(to_json(o))), to_json(o));
  try {
    episode_options_from_json({{"windows", {50, 0}}});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "episode.windows[1]");
  }
  try {
    episode_options_from_json({{"on_reach", "stop"}});
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "episode.on_reach");
  }
}

// A learner that records what the runner tells it.
class recording_learner final : public controller {
 public:
  void reset(const episode_context& ctx) override {
    context = ctx;
    ++resets;
  }
  command act(const observation& obs) override {
    last_step_seen = obs.step;
    return command::steer(0.5, 0.3 * obs.ball_angle_deg);
  }
  bool learns() const override { return true; }
  void learn(const observation& next, double reward) override {
    ++learn_calls;
    reward_sum += reward;
    if (next.events.episode_end) ++terminal_flags;
    if (next.events.ball_reached) ++reaches;
  }
  void end_episode(const observation& last) override { end_step = last.step; }
  controller_ptr clone() const override { return std::make_unique<recording_learner>(*this); }

  episode_context context;
  int resets = 0;
  std::uint64_t last_step_seen = 0;
  std::uint64_t learn_calls = 0;
  double reward_sum = 0.0;
  int terminal_flags = 0;
  std::uint64_t reaches = 0;
  std::uint64_t end_step = 0;
};

class reach_reward final : public reward_function {
 public:
  double reward(const observation& before, const command&, const observation& after) override {
    EXPECT_EQ(before.step + 1, after.step);
    return after.events.ball_reached ? 1.0 : 0.0;
  }
};

class counting_observer final : public step_observer {
 public:
  void on_step(const observation&, const command& cmd, const observation&) override {
    ++steps;
    if (cmd.mode == command_mode::steer) ++steer_commands;
  }
  int steps = 0;
  int steer_commands = 0;
};

TEST(Episode, LearnersGetRewardsAndTheEpisodeEnd) {
  episode_runner runner(world_def{}, steps(1200));
  const scenario_ptr sc = make_scenario("random");
  recording_learner learner;
  reach_reward reward;
  counting_observer observer;
  episode_hooks hooks;
  hooks.reward = &reward;
  hooks.observer = &observer;
  const episode_metrics m = runner.run(*sc, learner, 77, 5, hooks);
  EXPECT_EQ(learner.resets, 1);
  EXPECT_EQ(learner.context.seed, 77u);
  EXPECT_EQ(learner.context.episode_index, 5u);
  EXPECT_EQ(learner.context.max_steps, 1200u);
  EXPECT_EQ(learner.learn_calls, 1200u);
  EXPECT_EQ(learner.last_step_seen, 1199u);
  EXPECT_EQ(learner.terminal_flags, 1);
  EXPECT_EQ(learner.end_step, 1200u);
  EXPECT_GT(m.balls_reached, 0u);
  EXPECT_EQ(learner.reaches, m.balls_reached);
  EXPECT_EQ(learner.reward_sum, static_cast<double>(m.balls_reached));
  EXPECT_EQ(observer.steps, 1200);
  EXPECT_EQ(observer.steer_commands, 1200);
}

TEST(Episode, TheTraceSeesEveryStep) {
  episode_runner runner(world_def{}, steps(30));
  const scenario_ptr sc = make_scenario("centre");
  const controller_ptr c = make_controller("pursue");
  std::ostringstream out;
  {
    trace_writer trace(out, trace_format::csv);
    episode_hooks hooks;
    hooks.trace = &trace;
    runner.run(*sc, *c, 1, 0, hooks);
  }
  std::istringstream in(out.str());
  int lines = 0;
  for (std::string line; std::getline(in, line);)
    ++lines;
  EXPECT_EQ(lines, 1 + 1 + 30);  // header, the start, 30 steps
}

TEST(Episode, RunEpisodesGivesTheSameResultsAtAnyThreadCount) {
  const scenario_ptr sc = make_scenario("random");
  const controller_ptr proto = make_controller("random");
  const auto one = run_episodes(world_def{}, steps(300), *sc, *proto, 5, 10, 8, 1);
  const auto two = run_episodes(world_def{}, steps(300), *sc, *proto, 5, 10, 8, 2);
  ASSERT_EQ(one.size(), 8u);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].episode_index, 10 + i);
    EXPECT_EQ(to_json(one[i]), to_json(two[i]));
  }
  EXPECT_NE(to_json(one[0]), to_json(one[1]));
}

// FNV-1a over raw bytes.
struct fnv {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 0x100000001b3ULL;
    }
  }
  void num(double x) { bytes(&x, sizeof x); }
  void num(std::uint64_t x) { bytes(&x, sizeof x); }
};

std::uint64_t hash_of(const std::vector<episode_metrics>& all) {
  fnv f;
  for (const auto& m : all) {
    f.num(m.final_robot.x_m);
    f.num(m.final_robot.y_m);
    f.num(m.final_robot.heading_rad);
    f.num(m.final_robot.heading_cos);
    f.num(m.final_robot.heading_sin);
    f.num(m.final_robot.left_mps);
    f.num(m.final_robot.right_mps);
    f.num(m.final_ball.x_m);
    f.num(m.final_ball.y_m);
    f.num(m.final_ball.vx_mps);
    f.num(m.final_ball.vy_mps);
    f.num(m.steps);
    f.num(m.balls_reached);
    f.num(m.time_to_reach_sum_s);
    f.num(m.abs_ball_angle_sum_deg);
    f.num(m.wall_contacts);
    f.num(m.wall_contact_steps);
    f.num(m.close_to_wall_steps);
    f.num(m.ball_contacts);
    f.num(m.reversals);
    f.num(m.distance_m);
    for (const auto& w : m.windows)
      for (const double x : w.mean_abs_ball_angle_deg)
        f.num(x);
  }
  return f.h;
}

// 100 fixed episodes of `pursue` on `random` (seed 2024, 600 steps each), each task writing its
// own slot. The value was stored once from this implementation: a change to the physics, the
// sensors, the scenarios or the metrics changes it, deliberately.
constexpr std::uint64_t golden_pursue_hash = 0xa62f10165fb9c810ULL;

std::vector<episode_metrics> pursue_batch(int threads) {
  const world_def world;
  const scenario_ptr sc = make_scenario("random");
  const controller_ptr proto = make_controller("pursue");
  const episode_options options = steps(600);
  std::vector<episode_metrics> out(100);
  auto task = [&](std::size_t i) {
    episode_runner runner(world, options);
    const controller_ptr c = proto->clone();
    out[i] = runner.run(*sc, *c, 2024, i);
  };
#if defined(__SANITIZE_THREAD__)
  // The distribution's libtbb is not instrumented, so ThreadSanitizer reports its internals;
  // plain threads check the simulator's own thread safety instead (as core/parallel.hpp does).
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < out.size(); i = next++)
        task(i);
    });
  for (auto& t : pool)
    t.join();
#else
  tbb::task_arena arena(threads);
  arena.execute([&] { tbb::parallel_for(std::size_t{0}, out.size(), task); });
#endif
  return out;
}

TEST(SimParallel, GoldenHashAtOneTwoAndFourThreads) {
  const std::uint64_t h1 = hash_of(pursue_batch(1));
  const std::uint64_t h2 = hash_of(pursue_batch(2));
  const std::uint64_t h4 = hash_of(pursue_batch(4));
  EXPECT_EQ(h1, h2);
  EXPECT_EQ(h1, h4);
  EXPECT_EQ(h1, golden_pursue_hash) << std::hex << "0x" << h1;
}

TEST(SimParallel, RunEpisodesMatchesTheGoldenBatch) {
  const scenario_ptr sc = make_scenario("random");
  const controller_ptr proto = make_controller("pursue");
  EXPECT_EQ(hash_of(run_episodes(world_def{}, steps(600), *sc, *proto, 2024, 0, 100, 2)),
            hash_of(pursue_batch(1)));
}

}  // namespace
}  // namespace gnp::sim

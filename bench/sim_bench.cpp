// Simulator throughput: control steps per second with sensors and the `pursue` controller
// (the figure the design targets: 10 million steps per second per core, 1 substep), and its
// parts. Pin to one core for stable figures: taskset -c 1 gnp_bench_sim.

#include <benchmark/benchmark.h>

#include "sim/controllers/pursue.hpp"
#include "sim/episode.hpp"
#include "sim/scenarios/random.hpp"
#include "sim/world.hpp"

namespace {

using namespace gnp::sim;

// Whole control steps: controller, command conversion, physics, reach check, sensors, metrics.
void BM_sim_episode_pursue(benchmark::State& state) {
  world_def def;
  def.substeps = static_cast<int>(state.range(0));
  episode_options options;
  options.steps = 100000;
  episode_runner runner(def, options);
  const random_scenario sc(def, 0.05, 0.3);
  pursue_controller ctrl(0.6, 0.3, 20.0, 90.0);
  std::uint64_t episode = 0;
  std::uint64_t steps = 0;
  for (auto _ : state) {
    const episode_metrics m = runner.run(sc, ctrl, 1, episode++);
    steps += m.steps;
    benchmark::DoNotOptimize(m.balls_reached);
  }
  state.counters["steps_per_second"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
      benchmark::Counter::kIs1000);
  state.SetItemsProcessed(static_cast<std::int64_t>(steps));
}
BENCHMARK(BM_sim_episode_pursue)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

// Physics and sensors alone, with a fixed arc command.
void BM_world_step_and_sense(benchmark::State& state) {
  world w{world_def{}};
  observation obs;
  const wheel_speeds cmd{0.45, 0.5};
  for (auto _ : state) {
    w.step(cmd);
    w.sense(obs);
    benchmark::DoNotOptimize(obs.ball_angle_deg);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_world_step_and_sense);

void BM_sense(benchmark::State& state) {
  world w{world_def{}};
  w.reset(robot_state::at(0.4, 0.5, 0.3), ball_state{1.0, 0.9, 0.0, 0.0});
  observation obs;
  for (auto _ : state) {
    w.sense(obs);
    benchmark::DoNotOptimize(obs);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_sense);

}  // namespace

BENCHMARK_MAIN();

// GNP execution cost: one GNP-RL control step (the program alone), and one full controlled step
// (the program with online Sarsa, the simulator with sensors, reward and fitness observation),
// for the genome space of configs/gnp-rl-pursuit.json (2 sub-nodes, 43 nodes), target 200 ns;
// and the flagship's full controlled step (configs/gnp-frl.json: simulator, graph, trained
// Fuzzy-RL nodes, fitness observation), target 250 ns. Pin to one core for stable figures:
// taskset -c 1 gnp_bench_gnp.

#include <benchmark/benchmark.h>

#include "control/model_store.hpp"
#include "core/experiment.hpp"
#include "core/json_io.hpp"
#include "evo/gnp_program.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "soccer/soccer_problem.hpp"

namespace {

using namespace gnp;

const nlohmann::json& config() {
  static const nlohmann::json c =
      read_json_file(std::string(GNP_SOURCE_DIR) + "/configs/gnp-rl-pursuit.json");
  return c;
}

const evo::gnp_space& space() {
  static const evo::gnp_space s(config().at("genome").at("params"));
  return s;
}

/// A genome evolved for a few generations would be better; a random one visits more nodes per
/// step (fewer processing nodes reached early), so it is the harder case for the executor.
evo::gnp_genome genome() {
  rng r(42);
  return space().random(r);
}

void BM_gnp_control_step(benchmark::State& state) {
  evo::gnp_program p(space(), genome());
  p.reset({1, 0});
  std::vector<sim::observation> inputs(256);
  rng r(7);
  for (auto& o : inputs) {
    o.ball_angle_deg = r.uniform(-180.0, 180.0);
    o.ball_distance_m = r.uniform(0.0, 1.5);
    o.wall_distance_m = r.uniform(0.04, 0.6);
    o.wall_angle_deg = r.uniform(-180.0, 180.0);
    o.heading_deg = r.uniform(-180.0, 180.0);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const sim::command c = p.act(inputs[k++ & 255]);
    p.learn(inputs[k & 255], 0.01);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_gnp_control_step);

/// Evaluations of `g` on the episodes of successive generations, counted in control steps.
void evaluate_repeatedly(benchmark::State& state, const soccer::soccer_problem& prob,
                         evo::gnp_genome& g) {
  std::uint64_t steps = 0;
  std::uint64_t generation = 0;
  for (auto _ : state) {
    const eval_context ctx{1, generation++, 0, tag("evaluate")};
    const soccer::soccer_run run = prob.run(g, ctx);
    for (const auto& e : run.episodes)
      steps += e.steps;
    benchmark::DoNotOptimize(run.result.fitness);
  }
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
      benchmark::Counter::kIs1000);
  state.SetItemsProcessed(static_cast<std::int64_t>(steps));
}

void BM_gnp_rl_controlled_step(benchmark::State& state) {
  const nlohmann::json resolved_problem =
      problem_registry<evo::gnp_genome>().resolve(config().at("problem"), "problem");
  const soccer::soccer_problem prob(resolved_problem.at("params"), space());
  evo::gnp_genome g = genome();
  evaluate_repeatedly(state, prob, g);
}
BENCHMARK(BM_gnp_rl_controlled_step)->Unit(benchmark::kMillisecond);

/// The flagship's config resolved (so its node training configs get their seeds, as in a run
/// of seed 1).
const nlohmann::json& flagship_config() {
  static const nlohmann::json c =
      resolve_config(read_json_file(std::string(GNP_SOURCE_DIR) + "/configs/gnp-frl.json"));
  return c;
}

/// The flagship's space with its trained nodes bound to an in-memory model store: the models
/// are trained once, when the first flagship benchmark starts (a few seconds, outside the timed
/// loop).
const evo::gnp_space& flagship_space() {
  static control::model_store models;
  static const evo::gnp_space s = [] {
    evo::gnp_space space(flagship_config().at("genome").at("params"));
    space.bind_models(models);
    return space;
  }();
  return s;
}

/// Evaluations of random flagship genomes: the share of steps each node drives varies with the
/// genome, so `genome` seeds select a few different mixes (the evolved bests mostly run the
/// near-wall node, the costliest, on every step).
void BM_flagship_controlled_step(benchmark::State& state) {
  const nlohmann::json resolved_problem =
      problem_registry<evo::gnp_genome>().resolve(flagship_config().at("problem"), "problem");
  const soccer::soccer_problem prob(resolved_problem.at("params"), flagship_space());
  rng r(static_cast<std::uint64_t>(state.range(0)));
  evo::gnp_genome g = flagship_space().random(r);
  evaluate_repeatedly(state, prob, g);
}
BENCHMARK(BM_flagship_controlled_step)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

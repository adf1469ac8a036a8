// Demonstrates the example plug-in: finds `time_near_ball` in the registry by id, as a config
// would name it, and scores scripted simulator episodes of a ball-chasing and an idle robot.
// Exits with 1 if the plug-in is missing or scores implausibly (this is a ctest test).

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "fitness/fitness_function.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace {

class scoring final : public gnp::sim::step_observer {
 public:
  explicit scoring(gnp::fitness::fitness_function& f) : m_f(f) {}
  void on_step(const gnp::sim::observation& before, const gnp::sim::command& cmd,
               const gnp::sim::observation& after) override {
    m_f.observe(before, cmd, after);
  }

 private:
  gnp::fitness::fitness_function& m_f;
};

// Mean score of episodes 0..n-1 (seed 5) of `controller` from random starts, 10 s each.
double mean_score(gnp::fitness::fitness_function& f, const char* controller, int n) {
  const gnp::sim::world_def world;
  gnp::sim::episode_options options;
  options.steps = 600;
  gnp::sim::episode_runner runner(world, options);
  const auto sc = gnp::sim::scenario_registry().create("random", "scenario", world);
  const auto ctrl = gnp::sim::controller_registry().create(controller, "controller");
  scoring observer(f);
  gnp::sim::episode_hooks hooks;
  hooks.observer = &observer;
  double sum = 0.0;
  for (int e = 0; e < n; ++e) {
    f.begin();
    runner.run(*sc, *ctrl, 5, static_cast<std::uint64_t>(e), hooks);
    sum += f.finish().score;
  }
  return sum / n;
}

}  // namespace

int main() {
  const auto& registry = gnp::fitness::fitness_function_registry();
  if (registry.find("time-near-ball") == nullptr) {
    std::fprintf(stderr, "time_near_ball is not registered\n");
    return 1;
  }
  const nlohmann::json spec = {{"id", "time-near-ball"}, {"params", {{"radius_m", 0.2}}}};
  std::printf("resolved: %s\n", registry.resolve(spec, "fitness").dump().c_str());
  auto f = registry.create(spec, "fitness");
  const double chasing = mean_score(*f, "pursue", 5);
  const double idle = mean_score(*f, "idle", 5);
  std::printf("time_near_ball: pursue %.4f, idle %.4f\n", chasing, idle);
  bool ok =
      std::isfinite(chasing) && chasing > 0.0 && chasing <= 1.0 && idle >= 0.0 && chasing > idle;
  try {
    registry.create({{"id", "time-near-ball"}, {"params", {{"radius", 0.2}}}}, "fitness");
    std::fprintf(stderr, "a misspelt parameter was accepted\n");
    ok = false;
  } catch (const gnp::input_error& e) {
    std::printf("refused: %s\n", e.what());
    ok = ok && std::string(e.what()).find("fitness.params.radius") != std::string::npos;
  }
  if (!ok) std::fprintf(stderr, "time_near_ball scored implausibly\n");
  return ok ? 0 : 1;
}

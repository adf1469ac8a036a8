// Trained model files, as `gnp eval --model FILE [--online]` reads them: the controller built
// and its learned state restored (control::load_model, in both modes), then driven for one short
// episode of the held-out test set (sim::run_episodes), where a table that does not fit its
// controller would be indexed. A model naming a `trained` controller is refused, untrained.

#include <cstddef>
#include <cstdint>
#include <string>

#include "control/model.hpp"
#include "fuzz/fuzz_input.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace {

struct batch {
  gnp::sim::world_def world;
  gnp::sim::episode_options options;
  gnp::sim::scenario_ptr scenario;
  batch() {
    options.steps = 120;
    scenario = gnp::sim::scenario_registry().create("test-set", "--scenario", world);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const batch b;
  const std::string file = gnp::fuzz::input_file(data, size, "model.json").string();
  const nlohmann::json doc = nlohmann::json::parse(data, data + size, nullptr, false, true);
  for (const char* mode : {"", "learning"}) {
    gnp::fuzz::refusing([&] {
      const gnp::sim::controller_ptr c = gnp::control::load_model(file, mode);
      gnp::sim::run_episodes(b.world, b.options, *b.scenario, *c, 1, 0, 1, 1);
    });
  }
  return 0;
}

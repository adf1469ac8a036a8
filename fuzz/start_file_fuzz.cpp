// Start files, as `gnp sim --start FILE` reads them: parsed and checked against the field
// (sim::load_start_file), made the `fixed` scenario, and run for one short episode with the
// pursuit controller (sim::run_episodes), where a start the checks let through meets the physics.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_input.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "sim/scenarios/fixed.hpp"
#include "sim/world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gnp::sim::world_def world;
  static const gnp::sim::controller_ptr pursue =
      gnp::sim::controller_registry().create("pursue", "--controller");
  const std::string file = gnp::fuzz::input_file(data, size, "start.json").string();
  gnp::fuzz::refusing([&] {
    const gnp::sim::start_state start = gnp::sim::load_start_file(file, world);
    const gnp::sim::fixed_scenario scenario(world, start);
    gnp::sim::episode_options options;
    options.steps = 120;
    gnp::sim::run_episodes(world, options, scenario, *pursue, 1, 0, 1, 1);
  });
  return 0;
}

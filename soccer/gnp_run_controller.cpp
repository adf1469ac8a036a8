#include "soccer/gnp_run_controller.hpp"

#include "core/error.hpp"
#include "soccer/run_directory.hpp"
#include "soccer/test_battery.hpp"

namespace gnp::soccer {

sim::controller_ptr run_individual_controller(const std::filesystem::path& run_dir,
                                              std::size_t rank, bool online) {
  const soccer_experiment x = load_run_experiment(run_dir);
  const run_population loaded = load_newest_population(x, run_dir);
  if (rank < 1 || rank > loaded.pop.size())
    throw input_error("rank", "must be in [1, " + std::to_string(loaded.pop.size()) + "], got " +
                                  std::to_string(rank));
  // The program copies what it needs from the space, so it outlives the experiment built here.
  return test_program(*x.space, loaded.pop[loaded.order[rank - 1]].genome, x.soccer->rl(), online);
}

namespace {
[[maybe_unused]] const bool gnp_run_controller_registered = [] {
  gnp::param_spec run;
  run.name = "run";
  run.type = gnp::param_type::string;
  run.required = true;
  run.doc = "run directory of a GNP soccer experiment";
  sim::controller_registry().add(
      {"gnp-run", "an individual of a GNP run's newest checkpoint (rank 1: the fittest)",
       gnp::schema({run})
           .integer("rank", 1, 1, std::nullopt, "1: the fittest, 2: the next, ...")
           .boolean("online", false, "keep learning Q-values during the test (GNP-RL)"),
       [](const nlohmann::json& p) -> sim::controller_ptr {
         try {
           return run_individual_controller(p.at("run").get<std::string>(),
                                            p.at("rank").get<std::size_t>(),
                                            p.at("online").get<bool>());
         } catch (const input_error& e) {
           throw input_error("run", e.what());
         }
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::soccer

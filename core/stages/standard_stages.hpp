#pragma once
// Registers the generic stages for genome type G: evaluate, hill_climb, log, checkpoint, select,
// vary, and the island model's migrate. A genome kind calls this once from its registration unit,
// naming the neighbour move its hill-climbing uses when a config names none (null: none, the
// config must name one).

#include "core/islands/migrate_stage.hpp"
#include "core/stages/checkpoint_stage.hpp"
#include "core/stages/evaluate.hpp"
#include "core/stages/hill_climb.hpp"
#include "core/stages/log.hpp"
#include "core/stages/select.hpp"
#include "core/stages/vary.hpp"

namespace gnp {

template <Genome G>
void register_standard_stages(const nlohmann::json& default_move = nullptr) {
  auto& reg = stage_registry<G>();
  reg.add({"evaluate", "Evaluates individuals without fitness, in parallel (all of them if 'all').",
           schema().boolean("all", false, "re-evaluate every individual, elites included"),
           [](const nlohmann::json& p, const stage_setup<G>&) -> std::unique_ptr<stage<G>> {
             return std::make_unique<evaluate_stage<G>>(p.at("all").get<bool>());
           }});
  reg.add({"log", "Appends the generation's statistics to the history and stats.csv.", schema(),
           [](const nlohmann::json&, const stage_setup<G>&) -> std::unique_ptr<stage<G>> {
             return std::make_unique<log_stage<G>>();
           }});
  reg.add({"checkpoint",
           "Writes the generation's checkpoint and best.json (exactly one per pipeline).", schema(),
           [](const nlohmann::json&, const stage_setup<G>& setup) -> std::unique_ptr<stage<G>> {
             return std::make_unique<checkpoint_stage<G>>(setup.index + 1);
           }});
  reg.add({"migrate",
           "Island model migration per the config's `islands` (put before `checkpoint` "
           "automatically); does nothing in a run without islands.",
           schema(), [](const nlohmann::json&, const stage_setup<G>&) -> std::unique_ptr<stage<G>> {
             return std::make_unique<migrate_stage<G>>();
           }});
  reg.add({"select", "Tournament selection of the parent pool.",
           schema().integer("tournament_size", 2, 1, 1000,
                            "individuals per tournament; 1 is uniform random selection"),
           [](const nlohmann::json& p, const stage_setup<G>&) -> std::unique_ptr<stage<G>> {
             return std::make_unique<tournament_select_stage<G>>(
                 static_cast<std::size_t>(p.at("tournament_size").get<long long>()));
           }});
  reg.add({"vary", "Builds the next population: elites, crossover offspring, mutation offspring.",
           schema()
               .integer("elites", 1, 0, std::nullopt, "fittest individuals copied unchanged")
               .add({"crossover_offspring",
                     param_type::integer,
                     nullptr,
                     0.0,
                     std::nullopt,
                     {},
                     "children made by crossover; null: all slots left after elites and "
                     "mutation_offspring",
                     false,
                     true})
               .integer("mutation_offspring", 0, 0, std::nullopt, "children made by mutation alone")
               .boolean("mutate_crossover_offspring", true,
                        "apply the mutation to crossover children as well")
               .any("crossover", nullptr, "crossover operator {id, params} (see gnp list)")
               .any("mutation", nullptr, "mutation operator {id, params} (see gnp list)"),
           [](const nlohmann::json& p, const stage_setup<G>& setup) -> std::unique_ptr<stage<G>> {
             vary_makeup m;
             m.elites = static_cast<std::size_t>(p.at("elites").get<long long>());
             m.mutation_offspring =
                 static_cast<std::size_t>(p.at("mutation_offspring").get<long long>());
             m.mutate_crossover_offspring = p.at("mutate_crossover_offspring").get<bool>();
             const std::size_t fixed = m.elites + m.mutation_offspring;
             if (fixed > setup.population_size)
               throw input_error("elites", "elites + mutation_offspring = " +
                                               std::to_string(fixed) + " exceeds population_size " +
                                               std::to_string(setup.population_size));
             m.crossover_offspring =
                 p.at("crossover_offspring").is_null()
                     ? setup.population_size - fixed
                     : static_cast<std::size_t>(p.at("crossover_offspring").get<long long>());
             if (fixed + m.crossover_offspring != setup.population_size)
               throw input_error("crossover_offspring",
                                 "elites + crossover_offspring + mutation_offspring must equal "
                                 "population_size " +
                                     std::to_string(setup.population_size) + ", got " +
                                     std::to_string(fixed + m.crossover_offspring));
             if (m.elites == setup.population_size)
               throw input_error("elites", "leaves no room for offspring");
             std::unique_ptr<crossover<G>> cx;
             if (m.crossover_offspring > 0) {
               if (p.at("crossover").is_null())
                 throw input_error("crossover", "is required when crossover_offspring > 0");
               cx = crossover_registry<G>().create(p.at("crossover"), "crossover", setup.space);
             }
             std::unique_ptr<mutation<G>> mut;
             if (m.mutation_offspring > 0 || m.mutate_crossover_offspring) {
               if (p.at("mutation").is_null()) throw input_error("mutation", "is required");
               mut = mutation_registry<G>().create(p.at("mutation"), "mutation", setup.space);
             }
             return std::make_unique<vary_stage<G>>(m, std::move(cx), std::move(mut));
           },
           [](nlohmann::json p, const std::string& path) {
             if (!p.at("crossover").is_null())
               p["crossover"] =
                   crossover_registry<G>().resolve(p.at("crossover"), join_path(path, "crossover"));
             if (!p.at("mutation").is_null())
               p["mutation"] =
                   mutation_registry<G>().resolve(p.at("mutation"), join_path(path, "mutation"));
             return p;
           }});
  reg.add(
      {"hill-climb",
       "Local search on the top individuals: single-gene moves kept only if fitness improves.",
       schema()
           .integer("top_k", 3, 1, std::nullopt, "how many of the fittest to improve")
           .integer("attempts", 10, 1, std::nullopt, "moves tried per individual")
           .integer("every", 1, 1, std::nullopt, "run every this many generations")
           .any("move", default_move, "neighbour move: a mutation {id, params} changing one gene")
           .string("genes", "all", {"all", "used"},
                   "genes a move may change: all, or those of the units (gnp: nodes) the "
                   "individual's evaluation of this generation executed"),
       [](const nlohmann::json& p, const stage_setup<G>& setup) -> std::unique_ptr<stage<G>> {
         if (p.at("move").is_null()) throw input_error("move", "is required");
         return std::make_unique<hill_climb_stage<G>>(
             static_cast<std::size_t>(p.at("top_k").get<long long>()),
             static_cast<std::size_t>(p.at("attempts").get<long long>()),
             static_cast<std::size_t>(p.at("every").get<long long>()),
             mutation_registry<G>().create(p.at("move"), "move", setup.space),
             // Configs resolved before the field existed lack it and mean all genes.
             p.value("genes", std::string("all")) == "used");
       },
       [](nlohmann::json p, const std::string& path) {
         if (!p.at("move").is_null())
           p["move"] = mutation_registry<G>().resolve(p.at("move"), join_path(path, "move"));
         return p;
       }});
}

}  // namespace gnp

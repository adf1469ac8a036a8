#include "soccer/soccer_problem.hpp"

#include "core/error.hpp"
#include "sim/world.hpp"

namespace gnp::soccer {

using control::reward_registry;
using fitness::fitness_function_registry;

namespace {

nlohmann::json default_episode() {
  return {{"steps", 600}};
}

}  // namespace

const schema& soccer_problem::param_schema() {
  static const schema s = [] {
    schema t;
    t.any("world", nullptr, "field and robot definition (null: FIRA MiroSot defaults)");
    t.any("episode", default_episode(), "episode options: steps, on_reach, reach_point, ...");
    t.integer("episodes", 3, 1, 100000, "episodes per evaluation");
    t.any("scenario", "random", "scenario of the starts: an id or {id, params}");
    t.any("fitness", "ball-pursuit", "fitness function: an id or {id, params}");
    t.any("reward", "pursuit-progress",
          "GNP-RL per-step reward: an id or {id, params}; null: none");
    t.add({"learning",
           param_type::boolean,
           nullptr,
           std::nullopt,
           std::nullopt,
           {},
           "null: the genome space's setting; true/false overrides it",
           false,
           true});
    t.add({"epsilon",
           param_type::number,
           nullptr,
           0.0,
           1.0,
           {},
           "null: the genome space's setting; a number overrides it",
           false,
           true});
    return t;
  }();
  return s;
}

soccer_problem::soccer_problem(const nlohmann::json& params, const evo::gnp_space& space)
    : m_space(space) {
  const nlohmann::json p = param_schema().resolve(params, "");
  m_world = sim::world_def_from_json(p.at("world"), "world");
  m_episode = sim::episode_options_from_json(p.at("episode"), "episode");
  m_episodes = static_cast<std::size_t>(p.at("episodes").get<long long>());
  m_scenario = sim::scenario_registry().create(p.at("scenario"), "scenario", m_world);
  m_fitness = fitness_function_registry().create(p.at("fitness"), "fitness");
  if (!p.at("reward").is_null()) m_reward = reward_registry().create(p.at("reward"), "reward");
  m_rl = space.rl();
  if (!p.at("learning").is_null()) m_rl.learning = p.at("learning").get<bool>();
  if (!p.at("epsilon").is_null()) m_rl.set_epsilon(p.at("epsilon").get<double>());
  m_objective_names = m_fitness->objective_names();
}

evaluation soccer_problem::evaluate(evo::gnp_genome& genome, const eval_context& ctx) const {
  soccer_run r = run(genome, ctx);
  for (std::uint32_t i = 0; i < r.node_visits.size(); ++i)
    if (r.node_visits[i] > 0) r.result.used.push_back(i);
  return std::move(r.result);
}

soccer_run soccer_problem::run(evo::gnp_genome& genome, const eval_context& ctx,
                               const soccer_run_options& o) const {
  evo::rl_options rl = m_rl;
  if (o.learning) rl.learning = *o.learning;
  if (o.epsilon) rl.set_epsilon(*o.epsilon);
  evo::gnp_program program(m_space, genome, rl);
  program.set_stream_key(ctx.stream(tag("soccer.program")).next());
  soccer_run out = run_episodes(program, ctx.shared_stream(tag("soccer.episodes")).next(),
                                o.episodes.value_or(m_episodes), o.scenario);
  if (rl.learning) program.write_back(genome);
  out.node_visits = program.node_visits();
  out.sub_visits = program.sub_visits();
  out.guard_trips = program.guard_trips();
  return out;
}

soccer_run soccer_problem::run_episodes(sim::controller& controller, std::uint64_t episode_seed,
                                        std::size_t count, const sim::scenario* scenario) const {
  return run_scored_episodes({m_world, m_episode, scenario != nullptr ? *scenario : *m_scenario,
                              *m_fitness, m_reward.get()},
                             controller, episode_seed, count);
}

namespace {
[[maybe_unused]] const bool soccer_problem_registered = [] {
  problem_registry<evo::gnp_genome>().add(
      {"soccer",
       "GNP controllers on the field simulator: E episodes from the generation's starts, scored "
       "by a fitness function",
       soccer_problem::param_schema(),
       [](const nlohmann::json& p,
          const evo::gnp_space& space) -> std::unique_ptr<problem<evo::gnp_genome>> {
         return std::make_unique<soccer_problem>(p, space);
       },
       [](nlohmann::json p, const std::string& path) {
         p["world"] =
             sim::to_json(sim::world_def_from_json(p.at("world"), join_path(path, "world")));
         p["episode"] = sim::to_json(
             sim::episode_options_from_json(p.at("episode"), join_path(path, "episode")));
         p["scenario"] =
             sim::scenario_registry().resolve(p.at("scenario"), join_path(path, "scenario"));
         p["fitness"] =
             fitness_function_registry().resolve(p.at("fitness"), join_path(path, "fitness"));
         if (!p.at("reward").is_null())
           p["reward"] = reward_registry().resolve(p.at("reward"), join_path(path, "reward"));
         return p;
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::soccer

#include "control/trainer.hpp"

#include <cmath>
#include <sstream>

#include "control/model.hpp"
#include "control/reward.hpp"
#include "core/document_seal.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/parallel.hpp"
#include "core/rng.hpp"
#include "rl/epsilon_schedule.hpp"
#include "rl/learner_params.hpp"
#include "rl/policy.hpp"
#include "sim/scenario.hpp"

namespace gnp::control {

using nlohmann::json;

const gnp::schema& train_config::schema() {
  static const gnp::schema s = [] {
    gnp::schema out;
    out.string("description", "", {}, "free text")
        .any("controller", "fuzzy-rl", "learning controller: id or {id, params}")
        .any("reward", "pursuit", "reward function: id or {id, params}")
        .any("scenario", "random", "training scenario: id or {id, params}")
        .any("world", nullptr, "world definition; null: the default field")
        .any("episode", json{{"steps", 1200}}, "episode options (steps per training episode, ...)")
        .integer("steps", 120000, 1, 1e12, "total training steps")
        .integer("seed", 1, 0, {}, "run seed")
        .number("alpha", 0.1, 0.0, 1.0, "step size, (0, 1]")
        .number("gamma", 0.9, 0.0, 1.0, "discount, [0, 1]")
        .number("lambda", 0.0, 0.0, 1.0, "trace decay, [0, 1]")
        .number("initial_q", 0.0, {}, {}, "initial value of every q-value")
        .string("policy", "epsilon_greedy", {"epsilon_greedy", "softmax"}, "behaviour policy")
        .any("epsilon", json{{"kind", "linear"}, {"start", 0.2}, {"end", 0.01}, {"steps", 100000}},
             "exploration schedule: epsilon (or softmax temperature)")
        .string("epsilon_decay_per", "step", {"step", "episode"}, "what the schedule counts")
        .integer("curve_window", 50, 1, 1e12, "steps per learning-curve window")
        .any("selection", nullptr,
             "best of several runs: {candidates, episodes, reward, scenario}, kept by the mean "
             "validation return; null: one run");
    return out;
  }();
  return s;
}

train_config train_config::from_json(const json& j, const std::string& path) {
  train_config c;
  json r = schema().resolve(j, path);

  const double alpha = r.at("alpha").get<double>();
  rl::check_alpha(alpha, join_path(path, "alpha"));
  rl::learner_params lp;
  lp.alpha = alpha;
  lp.gamma = r.at("gamma").get<double>();
  lp.lambda = r.at("lambda").get<double>();
  lp.initial_q = r.at("initial_q").get<double>();
  const rl::epsilon_schedule schedule =
      rl::epsilon_schedule::parse(r.at("epsilon"), join_path(path, "epsilon"));
  r["epsilon"] = schedule;
  lp.policy = rl::policy(
      r.at("policy") == "softmax" ? rl::policy_kind::softmax : rl::policy_kind::epsilon_greedy,
      schedule,
      r.at("epsilon_decay_per") == "episode" ? rl::decay_unit::episode : rl::decay_unit::step);
  lp.validate(path);

  // The controller must be one that learns: its schema has the mode and learner parameters the
  // trainer sets.
  const std::string cpath = join_path(path, "controller");
  const plugin_ref ref = parse_plugin_ref(r.at("controller"), cpath);
  const auto& entry = sim::controller_registry().at(ref.id, join_path(cpath, "id"));
  if (entry.schema.find("mode") == nullptr || entry.schema.find("learner") == nullptr)
    throw input_error(join_path(cpath, "id"), "'" + ref.id + "' is not a learning controller");
  json params = ref.params.is_null() ? json::object() : ref.params;
  if (!params.is_object()) throw input_error(join_path(cpath, "params"), "must be an object");
  params["mode"] = "learning";
  params["learner"] = lp;
  c.controller =
      sim::controller_registry().resolve(json{{"id", ref.id}, {"params", params}}, cpath);
  r["controller"] = c.controller;

  c.reward = reward_registry().resolve(r.at("reward"), join_path(path, "reward"));
  r["reward"] = c.reward;
  c.world = sim::world_def_from_json(r.at("world"), join_path(path, "world"));
  r["world"] = sim::to_json(c.world);
  c.scenario = sim::scenario_registry().resolve(r.at("scenario"), join_path(path, "scenario"));
  r["scenario"] = c.scenario;
  c.episode = sim::episode_options_from_json(r.at("episode"), join_path(path, "episode"));
  r["episode"] = sim::to_json(c.episode);
  c.steps = static_cast<std::uint64_t>(r.at("steps").get<long long>());
  c.seed = static_cast<std::uint64_t>(r.at("seed").get<long long>());
  c.curve_window = static_cast<std::uint64_t>(r.at("curve_window").get<long long>());
  if (r.at("selection").is_null()) {
    // Absent from the resolved form, so that a config without it keeps the identity (and its
    // trained models the hash) it had before the key existed.
    r.erase("selection");
  } else {
    static const gnp::schema selection = [] {
      gnp::schema out;
      out.integer("candidates", 1, 1, 1000, "training runs to choose from")
          .integer("episodes", 12, 1, sim::max_episodes, "validation episodes per candidate")
          .any("reward", nullptr, "what the validation returns sum: a reward; null: the training's")
          .any("scenario", nullptr,
               "where the validation episodes start: a scenario, or a list (the episodes on "
               "each); null: the training's");
      return out;
    }();
    const std::string spath = join_path(path, "selection");
    r["selection"] = selection.resolve(r.at("selection"), spath);
    c.candidates = static_cast<std::uint64_t>(r["selection"].at("candidates").get<long long>());
    c.validation_episodes =
        static_cast<std::uint64_t>(r["selection"].at("episodes").get<long long>());
    json& reward = r["selection"]["reward"];
    if (!reward.is_null()) {
      reward = reward_registry().resolve(reward, join_path(spath, "reward"));
      (void)reward_registry().create(reward, join_path(spath, "reward"));
    }
    c.validation_reward = reward.is_null() ? c.reward : reward;
    json& scenario = r["selection"]["scenario"];
    if (scenario.is_null()) {
      c.validation_scenarios = {c.scenario};
    } else {
      // A list runs the episodes on each: one scenario per wall, say, where a mixed scenario
      // would draw a wall per respawn.
      const std::string at = join_path(spath, "scenario");
      const bool list = scenario.is_array();
      if (list && scenario.empty()) throw input_error(at, "needs at least one scenario");
      auto add = [&](json& ref, const std::string& ref_path) {
        ref = sim::scenario_registry().resolve(ref, ref_path);
        (void)sim::scenario_registry().create(ref, ref_path, c.world);
        c.validation_scenarios.push_back(ref);
      };
      if (!list) add(scenario, at);
      for (std::size_t i = 0; list && i < scenario.size(); ++i)
        add(scenario[i], join_path(at, i));
    }
  }
  // Build everything once, so a config the factories refuse fails here, not inside a run.
  (void)sim::controller_registry().create(c.controller, cpath);
  (void)reward_registry().create(c.reward, join_path(path, "reward"));
  (void)sim::scenario_registry().create(c.scenario, join_path(path, "scenario"), c.world);
  c.resolved = std::move(r);
  return c;
}

namespace {

class curve_recorder final : public sim::step_observer {
 public:
  curve_recorder(learning_curve& out, std::uint64_t window, double close_wall_m)
      : m_out(out), m_window(window), m_close_wall_m(close_wall_m) {
    m_out.window_steps = window;
  }
  void on_step(const sim::observation&, const sim::command&,
               const sim::observation& after) override {
    m_angle += std::abs(after.ball_angle_deg);
    if (after.wall_clearance_m < m_close_wall_m) ++m_close;
    if (after.events.ball_reached) ++m_reached;
    if (++m_count == m_window) {
      m_out.mean_abs_ball_angle_deg.push_back(m_angle / static_cast<double>(m_window));
      m_out.close_to_wall_steps.push_back(m_close);
      m_out.balls_reached.push_back(m_reached);
      m_angle = 0.0;
      m_close = m_reached = m_count = 0;
    }
  }

 private:
  learning_curve& m_out;
  std::uint64_t m_window;
  double m_close_wall_m;
  double m_angle = 0.0;
  std::uint64_t m_close = 0, m_reached = 0, m_count = 0;
};

/// Sums the reward a controller would be given, for a controller that does not learn.
class return_recorder final : public sim::step_observer {
 public:
  explicit return_recorder(sim::reward_function& reward) : m_reward(reward) {}
  void on_step(const sim::observation& before, const sim::command& cmd,
               const sim::observation& after) override {
    m_sum += m_reward.reward(before, cmd, after);
  }
  double sum() const noexcept { return m_sum; }

 private:
  sim::reward_function& m_reward;
  double m_sum = 0.0;
};

json greedy_spec(const json& learning_spec) {
  json spec = learning_spec;
  spec["params"]["mode"] = "greedy";
  return spec;
}

}  // namespace

json curve_summary(const learning_curve& c) {
  const std::size_t n = c.mean_abs_ball_angle_deg.size();
  if (n == 0) return nullptr;
  const std::size_t q = n / 4 > 0 ? n / 4 : 1;
  auto part = [&](std::size_t first, std::size_t count) {
    double angle = 0.0, close = 0.0, balls = 0.0;
    for (std::size_t i = first; i < first + count; ++i) {
      angle += c.mean_abs_ball_angle_deg[i];
      close += static_cast<double>(c.close_to_wall_steps[i]);
      balls += static_cast<double>(c.balls_reached[i]);
    }
    const double k = static_cast<double>(count);
    return json{{"windows", count},
                {"mean_abs_ball_angle_deg", angle / k},
                {"close_to_wall_steps", close / k},
                {"balls_reached", balls / k}};
  };
  return json{{"window_steps", c.window_steps},
              {"first_quarter", part(0, q)},
              {"last_quarter", part(n - q, q)}};
}

namespace {

train_result train_one(const train_config& config, std::uint64_t seed) {
  train_result out;
  out.seed = seed;
  out.chosen_seed = seed;
  sim::controller_ptr learner = sim::controller_registry().create(config.controller, "controller");
  reward_ptr reward = reward_registry().create(config.reward, "reward");
  const sim::scenario_ptr scenario =
      sim::scenario_registry().create(config.scenario, "scenario", config.world);
  curve_recorder recorder(out.curve, config.curve_window, config.episode.metrics.close_wall_m);
  sim::episode_hooks hooks;
  hooks.reward = reward.get();
  hooks.observer = &recorder;

  // Episodes run until the training steps are spent; with on_reach = end an episode may stop
  // early, so the count is the steps actually run, and the last episode is cut to fit.
  const std::uint64_t per_episode = config.episode.steps;
  std::uint64_t done = 0;
  std::uint64_t e = 0;
  sim::episode_runner runner(config.world, config.episode);
  while (done < config.steps) {
    const std::uint64_t left = config.steps - done;
    if (left >= per_episode) {
      done += runner.run(*scenario, *learner, seed, e, hooks).steps;
    } else {
      sim::episode_options last = config.episode;
      last.steps = left;
      sim::episode_runner short_runner(config.world, last);
      done += short_runner.run(*scenario, *learner, seed, e, hooks).steps;
    }
    ++e;
  }
  out.steps = done;
  out.episodes = e;

  const json training = {{"config", config.resolved},
                         {"seed", seed},
                         {"steps", out.steps},
                         {"episodes", out.episodes},
                         {"curve", curve_summary(out.curve)}};
  out.model = make_model(greedy_spec(config.controller), *learner, training);
  out.controller = model_controller(out.model, "");
  return out;
}

/// Mean return of the validation reward over the validation episodes, greedy.
double validation_return(const train_config& config, sim::controller& greedy, std::uint64_t seed) {
  reward_ptr reward = reward_registry().create(config.validation_reward, "selection.reward");
  return_recorder recorder(*reward);
  sim::episode_hooks hooks;
  hooks.observer = &recorder;
  sim::episode_runner runner(config.world, config.episode);
  // Training episodes are (seed, e) with e counting up from 0; validation runs on another
  // stream's seed, so no candidate is scored on starts it trained on.
  const std::uint64_t validation_seed = derive_key(seed, {tag("train.validation")});
  for (const json& ref : config.validation_scenarios) {
    const sim::scenario_ptr scenario =
        sim::scenario_registry().create(ref, "selection.scenario", config.world);
    for (std::uint64_t e = 0; e < config.validation_episodes; ++e)
      (void)runner.run(*scenario, greedy, validation_seed, e, hooks);
  }
  return recorder.sum() /
         static_cast<double>(config.validation_episodes * config.validation_scenarios.size());
}

}  // namespace

train_result train(const train_config& config, std::uint64_t seed) {
  if (config.candidates <= 1) return train_one(config, seed);
  train_result best;
  json scores = json::array();
  std::uint64_t chosen = 0;
  double best_score = 0.0;
  for (std::uint64_t k = 0; k < config.candidates; ++k) {
    // 31 bits, a seed any config can give as `seed`, so a candidate can be retrained alone.
    const std::uint64_t candidate_seed =
        k == 0 ? seed : derive_key(seed, {tag("train.candidate"), k}) >> 33;
    train_result r = train_one(config, candidate_seed);
    const double score = validation_return(config, *r.controller, seed);
    scores.push_back({{"seed", candidate_seed}, {"validation_return", score}});
    if (k == 0 || score > best_score) {
      best_score = score;
      chosen = k;
      best = std::move(r);
    }
  }
  best.seed = seed;
  best.model["training"]["seed"] = seed;
  best.model["training"]["selection"] = {
      {"candidates", scores}, {"chosen", chosen}, {"chosen_seed", best.chosen_seed}};
  // The candidate's model was sealed as its own single run; the edits above change its content.
  seal_document(best.model);
  return best;
}

std::vector<train_result> train_runs(const train_config& config, std::size_t runs, int threads) {
  if (runs == 0) throw input_error("runs", "must be >= 1, got 0");
  std::vector<train_result> out(runs);
  parallel_executor exec(threads);
  try {
    exec.for_each(runs, [&](std::size_t r) { out[r] = train(config, config.seed + r); });
  } catch (const slot_failure& e) {
    throw std::runtime_error("run " + std::to_string(e.slot()) + " (seed " +
                             std::to_string(config.seed + e.slot()) + "): " + e.what());
  }
  return out;
}

std::string curve_csv(const std::vector<train_result>& runs) {
  std::ostringstream os;
  if (runs.empty()) return {};
  const learning_curve& c0 = runs.front().curve;
  const std::size_t n = c0.mean_abs_ball_angle_deg.size();
  const char* names[] = {"mean_abs_ball_angle_deg", "close_to_wall_steps", "balls_reached"};
  auto value = [&](const train_result& r, int metric, std::size_t k) {
    switch (metric) {
      case 0:
        return r.curve.mean_abs_ball_angle_deg[k];
      case 1:
        return static_cast<double>(r.curve.close_to_wall_steps[k]);
      default:
        return static_cast<double>(r.curve.balls_reached[k]);
    }
  };
  os << "step";
  for (const char* name : names) {
    if (runs.size() == 1)
      os << ',' << name;
    else
      os << ',' << name << "_mean," << name << "_sd," << name << "_min," << name << "_max";
  }
  os << '\n';
  for (std::size_t k = 0; k < n; ++k) {
    os << (k + 1) * c0.window_steps;
    for (int m = 0; m < 3; ++m) {
      if (runs.size() == 1) {
        os << ',' << format_double(value(runs[0], m, k));
        continue;
      }
      double sum = 0.0, lo = value(runs[0], m, k), hi = lo;
      for (const auto& r : runs) {
        const double v = value(r, m, k);
        sum += v;
        lo = v < lo ? v : lo;
        hi = v > hi ? v : hi;
      }
      const double mean = sum / static_cast<double>(runs.size());
      double ss = 0.0;
      for (const auto& r : runs) {
        const double d = value(r, m, k) - mean;
        ss += d * d;
      }
      const double sd = std::sqrt(ss / static_cast<double>(runs.size() - 1));
      os << ',' << format_double(mean) << ',' << format_double(sd) << ',' << format_double(lo)
         << ',' << format_double(hi);
    }
    os << '\n';
  }
  return os.str();
}

}  // namespace gnp::control

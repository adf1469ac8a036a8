#pragma once
// The experiment kind of one genome type: resolves its configs and builds its engine.
// A genome kind registers one of these (and the standard stages) from its registration unit:
//
//   add_experiment_kind("real-vector", new basic_experiment_kind<real_vector>(pipeline_json));

#include <iostream>
#include <memory>

#include "core/engine.hpp"
#include "core/experiment.hpp"
#include "core/islands/island_hooks.hpp"
#include "core/operators.hpp"

namespace gnp {

template <Genome G>
class basic_experiment_kind final : public experiment_kind {
 public:
  explicit basic_experiment_kind(nlohmann::json default_pipeline)
      : m_default_pipeline(std::move(default_pipeline)) {}

  nlohmann::json default_pipeline() const override { return m_default_pipeline; }

  nlohmann::json resolve(const nlohmann::json& config) const override {
    nlohmann::json out = resolve_common_fields(config);
    const plugin_ref genome = parse_plugin_ref(out.at("genome"), "genome");
    nlohmann::json params = genome.params;
    // A space may read an earlier form of its parameters (gnp_space::upgrade_params).
    if constexpr (requires { G::space_type::upgrade_params(params); }) {
      try {
        params = G::space_type::upgrade_params(params);
      } catch (const input_error& e) {
        throw e.nested("genome.params");
      }
    }
    out["genome"] = {{"id", genome.id},
                     {"params", G::space_type::param_schema().resolve(params, "genome.params")}};
    // Building the space checks relations between its parameters (lower < upper, ...).
    const auto space = make_space(out.at("genome").at("params"));
    out["problem"] = problem_registry<G>().resolve(out.at("problem"), "problem");
    nlohmann::json pipeline = out.at("pipeline").is_null() ? m_default_pipeline : out["pipeline"];
    if (!pipeline.is_array() || pipeline.empty())
      throw input_error("pipeline", "must be a non-empty array of stages");
    if (out.contains("islands")) insert_migrate_stage(pipeline);
    std::size_t checkpoints = 0;
    for (std::size_t i = 0; i < pipeline.size(); ++i) {
      pipeline[i] = stage_registry<G>().resolve(pipeline[i], join_path("pipeline", i));
      if (pipeline[i].at("id") == "checkpoint") ++checkpoints;
    }
    if (checkpoints != 1)
      throw input_error("pipeline", "must hold exactly one 'checkpoint' stage, holds " +
                                        std::to_string(checkpoints));
    check_used_genes(pipeline);
    out["pipeline"] = pipeline;
    // Build once so relations checked by factories (make-up sums, operator ranges) fail here.
    build_parts(out);
    return out;
  }

  std::unique_ptr<experiment> create(const nlohmann::json& resolved) const override {
    return std::make_unique<runner>(resolved, config_identity_hash(resolved),
                                    build_parts(resolved));
  }

  std::map<std::string, std::string> field_docs(const nlohmann::json& resolved) const override {
    std::map<std::string, std::string> docs;
    for (const auto& p : G::space_type::param_schema().params())
      docs["/genome/params/" + p.name] = p.doc;
    add_plugin_docs(problem_registry<G>(), resolved.at("problem"), "/problem", docs);
    const auto& pipeline = resolved.at("pipeline");
    for (std::size_t i = 0; i < pipeline.size(); ++i) {
      const std::string prefix = "/pipeline/" + std::to_string(i);
      add_plugin_docs(stage_registry<G>(), pipeline[i], prefix, docs);
      const auto& params = pipeline[i].at("params");
      if (params.contains("crossover") && !params.at("crossover").is_null())
        add_plugin_docs(crossover_registry<G>(), params.at("crossover"),
                        prefix + "/params/crossover", docs);
      for (const char* key : {"mutation", "move"})
        if (params.contains(key) && !params.at(key).is_null())
          add_plugin_docs(mutation_registry<G>(), params.at(key), prefix + "/params/" + key, docs);
    }
    return docs;
  }

 private:
  using parts = typename engine<G>::parts;

  // What an evaluation used is scratch that no checkpoint holds: a resume after a checkpoint
  // between the evaluation and the stage that reads it would move other genes than the
  // uninterrupted run.
  static void check_used_genes(const nlohmann::json& pipeline) {
    bool record = false;
    for (std::size_t i = 0; i < pipeline.size(); ++i) {
      const std::string id = pipeline[i].at("id").get<std::string>();
      const nlohmann::json& params = pipeline[i].at("params");
      if (id == "evaluate") record = true;
      if (id == "checkpoint" || id == "vary") record = false;
      if (id == "hill-climb" && params.value("genes", std::string("all")) == "used" && !record)
        throw input_error(join_path(join_path(join_path("pipeline", i), "params"), "genes"),
                          "'used' needs an evaluate stage before it with no checkpoint or vary "
                          "stage between them (what the evaluation used is not in a checkpoint)");
    }
  }

  // Islands migrate right before the checkpoint, so that a checkpoint holds the population after
  // migration and a resume (after the checkpoint stage) never migrates twice.
  static void insert_migrate_stage(nlohmann::json& pipeline) {
    for (const auto& st : pipeline)
      if (st.is_object() && st.value("id", "") == "migrate") return;
    for (std::size_t i = 0; i < pipeline.size(); ++i) {
      const auto& st = pipeline[i];
      const bool checkpoint =
          st == "checkpoint" || (st.is_object() && st.value("id", "") == "checkpoint");
      if (checkpoint) {
        pipeline.insert(pipeline.begin() + static_cast<std::ptrdiff_t>(i),
                        nlohmann::json{{"id", "migrate"}});
        return;
      }
    }
  }

  template <class Registry>
  static void add_plugin_docs(const Registry& reg, const nlohmann::json& ref,
                              const std::string& prefix, std::map<std::string, std::string>& docs) {
    const auto* e = reg.find(ref.at("id").template get<std::string>());
    if (e == nullptr) return;
    docs[prefix + "/id"] = e->doc;
    for (const auto& p : e->schema.params())
      docs[prefix + "/params/" + p.name] = p.doc;
  }

  static std::unique_ptr<typename G::space_type> make_space(const nlohmann::json& params) {
    try {
      return std::make_unique<typename G::space_type>(params);
    } catch (const input_error& e) {
      throw e.nested("genome.params");
    }
  }

  static parts build_parts(const nlohmann::json& resolved) {
    parts p;
    p.space = make_space(resolved.at("genome").at("params"));
    p.prob = problem_registry<G>().create(resolved.at("problem"), "problem", *p.space);
    const auto& pipeline = resolved.at("pipeline");
    const auto n = resolved.at("population_size").get<std::size_t>();
    for (std::size_t i = 0; i < pipeline.size(); ++i) {
      const stage_setup<G> setup{*p.space, n, i};
      p.stages.push_back(stage_registry<G>().create(pipeline[i], join_path("pipeline", i), setup));
      p.stage_ids.push_back(pipeline[i].at("id").get<std::string>());
      if (p.stage_ids.back() == "checkpoint") p.checkpoint_index = i;
    }
    return p;
  }

  class runner final : public experiment {
   public:
    runner(const nlohmann::json& resolved, std::string hash, parts p)
        : m_engine(resolved, std::move(hash), std::move(p)) {}

    int run(const run_request& request) override {
      bind(request);
      parallel_executor executor(request.threads);
      return finish(m_engine.run(request.settings, executor), request);
    }

    int resume(const nlohmann::json& checkpoint, const run_request& request) override {
      bind(request);
      parallel_executor executor(request.threads);
      return finish(m_engine.resume(checkpoint, request.settings, executor), request);
    }

    island_result run_island(const run_request& request, const island_hooks& hooks) override {
      bind(request);
      connect(hooks);
      m_engine.state().next_id = hooks.first_id;
      parallel_executor executor(request.threads);
      return outcome(m_engine.run(request.settings, executor));
    }

    island_result resume_island(const nlohmann::json& checkpoint, const run_request& request,
                                const island_hooks& hooks) override {
      bind(request);
      connect(hooks);
      parallel_executor executor(request.threads);
      return outcome(m_engine.resume(checkpoint, request.settings, executor));
    }

   private:
    // Trained node models are got here, when the run starts, and not when the config is resolved
    // or the experiment built (which `gnp config validate` does): validating never trains.
    void bind(const run_request& request) {
      if constexpr (requires(typename G::space_type & s, model_source & m) { s.bind_models(m); }) {
        if (request.models != nullptr) m_engine.space().bind_models(*request.models);
      }
    }

    void connect(const island_hooks& hooks) {
      m_engine.state().seed = hooks.seed;
      m_engine.state().islands = hooks.link;
      m_engine.set_stop_coordinator(hooks.coordinate);
    }

    island_result outcome(stop_reason why) const {
      const auto& s = m_engine.state();
      island_result r;
      r.why = std::move(why);
      r.generation = s.generation;
      r.evaluations = s.evaluations;
      if (s.best) r.best = s.best->fitness;
      return r;
    }

    int finish(const stop_reason& why, const run_request& request) {
      const auto& s = m_engine.state();
      if (why.signal != 0) {
        std::cerr << "gnp: stopped by " << why.what << " after generation " << s.generation
                  << "; checkpoint written. Resume with: " << request.settings.command << " resume "
                  << request.settings.dir.string() << "\n";
        return 128 + why.signal;
      }
      if (!request.settings.quiet) {
        std::cerr << "gnp: finished (" << why.what << ") at generation " << s.generation << ", "
                  << s.evaluations << " evaluations, best fitness "
                  << (s.best ? format_double(s.best->fitness) : std::string("n/a")) << "\n";
      }
      return 0;
    }

    engine<G> m_engine;
  };

  nlohmann::json m_default_pipeline;
};

}  // namespace gnp

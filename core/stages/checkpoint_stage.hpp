#pragma once
// Stage `checkpoint`: writes RUN/checkpoints/gen-NNNNNN.json (see core/checkpoint.hpp) and
// RUN/best.json, the best individual so far. A resumed run continues with the next stage.
//
// Serialising and writing take a while for large populations (and fsync is slow on some
// disks), so the stage snapshots the state and writes it on a background thread while the next
// generation runs. Only one write is ever in flight: the next checkpoint, and the end of the
// run, wait for the previous one, and a failed write is reported there. The bytes written do
// not depend on this overlap.

#include <chrono>
#include <ctime>
#include <future>

#include "core/checkpoint.hpp"
#include "core/stage.hpp"

namespace gnp {

checkpoint_policy checkpoint_policy_from(const nlohmann::json& config);

template <Genome G>
class checkpoint_stage final : public stage<G> {
 public:
  explicit checkpoint_stage(std::size_t resume_stage) : m_resume_stage(resume_stage) {}
  ~checkpoint_stage() override {
    if (m_pending.valid()) m_pending.wait();
  }

  void run(engine_state<G>& s) override {
    if (s.settings == nullptr || s.settings->dir.empty()) return;
    finish();
    nlohmann::json timing = nlohmann::json::object();
    for (const auto& [id, seconds] : s.stage_seconds)
      timing["stage_seconds"][id] = seconds;
    timing["elapsed_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - s.started).count();
    timing["written_at_unix"] = static_cast<long long>(std::time(nullptr));
    // The snapshot shares nothing with the live state, so the next generation can go on.
    auto snapshot = std::make_shared<engine_state<G>>();
    snapshot->seed = s.seed;
    snapshot->config = s.config;
    snapshot->config_hash = s.config_hash;
    snapshot->generation = s.generation;
    snapshot->evaluations = s.evaluations;
    snapshot->next_id = s.next_id;
    snapshot->pop = s.pop;
    snapshot->best = s.best;
    snapshot->history = s.history;
    snapshot->problem_state = s.problem_state;
    const std::filesystem::path dir = s.settings->dir;
    const std::size_t resume_stage = m_resume_stage;
    m_pending = std::async(std::launch::async, [snapshot, timing, dir, resume_stage] {
      const nlohmann::json doc = make_checkpoint(*snapshot, resume_stage, timing);
      write_checkpoint_document(dir / "checkpoints", snapshot->generation, doc,
                                checkpoint_policy_from(snapshot->config));
      if (snapshot->best)
        write_file_atomic(dir / "best.json",
                          dump_pretty({{"generation", snapshot->generation},
                                       {"problem", snapshot->config.at("problem")},
                                       {"genome_kind", snapshot->config.at("genome").at("id")},
                                       {"individual", *snapshot->best}}));
    });
  }

  void finish() override {
    if (m_pending.valid()) m_pending.get();
  }

 private:
  std::size_t m_resume_stage;
  std::future<void> m_pending;
};

}  // namespace gnp

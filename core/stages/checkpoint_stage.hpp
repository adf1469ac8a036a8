#pragma once
// Stage `checkpoint`: writes RUN/checkpoints/gen-NNNNNN.json (see core/checkpoint.hpp) and
// RUN/best.json, the best individual so far. A resumed run continues with the next stage.

#include <chrono>
#include <ctime>

#include "core/checkpoint.hpp"
#include "core/stage.hpp"

namespace gnp {

checkpoint_policy checkpoint_policy_from(const nlohmann::json& config);

template <Genome G>
class checkpoint_stage final : public stage<G> {
 public:
  explicit checkpoint_stage(std::size_t resume_stage) : m_resume_stage(resume_stage) {}

  void run(engine_state<G>& s) override {
    if (s.settings == nullptr || s.settings->dir.empty()) return;
    nlohmann::json timing = nlohmann::json::object();
    for (const auto& [id, seconds] : s.stage_seconds)
      timing["stage_seconds"][id] = seconds;
    timing["elapsed_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - s.started).count();
    timing["written_at_unix"] = static_cast<long long>(std::time(nullptr));
    const nlohmann::json doc = make_checkpoint(s, m_resume_stage, timing);
    write_checkpoint_document(s.settings->dir / "checkpoints", s.generation, doc,
                              checkpoint_policy_from(s.config));
    if (s.best)
      write_file_atomic(s.settings->dir / "best.json",
                        dump_pretty({{"generation", s.generation},
                                     {"problem", s.config.at("problem")},
                                     {"genome_kind", s.config.at("genome").at("id")},
                                     {"individual", *s.best}}));
  }

 private:
  std::size_t m_resume_stage;
};

}  // namespace gnp

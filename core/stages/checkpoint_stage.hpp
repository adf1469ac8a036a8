#pragma once
// Stage `checkpoint`: writes RUN/checkpoints/gen-NNNNNN.json (see core/checkpoint.hpp) and
// RUN/best.json, the best individual so far. A resumed run continues with the next stage.
//
// Serialising and writing take a while for large populations (and fsync is slow on some
// disks), so the stage copies the state into a snapshot and encodes and writes it on a
// background thread while the next generation runs. On a machine whose cores all evaluate, that
// thread takes its time from the evaluation, so both halves are kept small: the copy reuses the
// previous snapshot's memory, and the text is written straight from the snapshot without a JSON
// document (core/checkpoint.hpp) into a buffer kept from one generation to the next. Only one
// write is ever in flight: the next checkpoint, and the end of the run, wait for the previous
// one, and a failed write is reported there. The bytes written do not depend on this overlap.
//
// With `checkpoint.every` N only generations divisible by N are written, and the last generation
// of a run (a stop criterion or a signal) always is: `finish` writes it when its generation was
// skipped. With `checkpoint.coalesce` (the default) a due generation whose predecessor's write
// is still in flight is skipped too, unless `keep_every` keeps it: the loop never waits for the
// disk, and the next generation after the write ends is written instead, the newest state. Which
// generations those are depends on timing; what each written one holds does not, and neither
// does anything the run computes. `coalesce: false` makes the written set depend only on the
// config again (runs then compare file for file).

#include <chrono>
#include <cstdint>
#include <ctime>
#include <future>
#include <optional>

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
    if (!m_policy) m_policy = checkpoint_policy_from(s.config);
    const bool due = s.generation % static_cast<std::uint64_t>(m_policy->every) == 0;
    const bool kept = m_policy->keep_every > 0 &&
                      s.generation % static_cast<std::uint64_t>(m_policy->keep_every) == 0;
    if (!due || (m_policy->coalesce && !kept && in_flight())) {
      m_unwritten = &s;
      return;
    }
    m_unwritten = nullptr;
    write(s);
  }

  void finish() override {
    if (m_unwritten != nullptr) {
      engine_state<G>& s = *m_unwritten;
      m_unwritten = nullptr;
      write(s);
    }
    wait();
  }

 private:
  void wait() {
    if (m_pending.valid()) m_pending.get();
  }

  bool in_flight() const {
    return m_pending.valid() &&
           m_pending.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
  }

  void write(engine_state<G>& s) {
    wait();
    nlohmann::json timing = nlohmann::json::object();
    for (const auto& [id, seconds] : s.stage_seconds)
      timing["stage_seconds"][id] = seconds;
    timing["elapsed_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - s.started).count();
    timing["written_at_unix"] = static_cast<long long>(std::time(nullptr));
    // The snapshot shares nothing with the live state, so the next generation can go on. It is
    // assigned into the previous generation's copy, whose vectors and strings already have the
    // capacity: the copy then allocates and frees next to nothing, where a fresh one would
    // allocate, and later free, every node of every genome.
    engine_state<G>& snap = m_snapshot;
    snap.seed = s.seed;
    snap.config = s.config;
    snap.config_hash = s.config_hash;
    snap.generation = s.generation;
    snap.evaluations = s.evaluations;
    snap.next_id = s.next_id;
    snap.pop = s.pop;
    snap.best = s.best;
    snap.last_stats = s.last_stats;
    snap.stats_csv_bytes = s.stats_csv_bytes;
    snap.problem_state = s.problem_state;
    snap.counters = s.counters;
    // The snapshot and the buffer are the task's alone: the next task starts only after finish()
    // has waited for this one.
    m_pending =
        std::async(std::launch::async, [&snap, buffer = &m_buffer, timing, dir = s.settings->dir,
                                        resume_stage = m_resume_stage, policy = *m_policy] {
          // The checkpoint names a length of stats.csv: those bytes reach the disk first.
          sync_file(dir / "stats.csv");
          encode_checkpoint(*buffer, snap, resume_stage, timing, policy.format);
          write_checkpoint_file(dir / "checkpoints", snap.generation, *buffer, policy);
          if (snap.best)
            write_file_atomic(dir / "best.json",
                              dump_pretty({{"generation", snap.generation},
                                           {"problem", snap.config.at("problem")},
                                           {"genome_kind", snap.config.at("genome").at("id")},
                                           {"individual", *snap.best}}));
        });
  }

  std::size_t m_resume_stage;
  std::optional<checkpoint_policy> m_policy;  ///< the config's, read at the first run
  /// The state of the newest generation when its checkpoint was skipped: the engine calls
  /// finish right after this stage at a stop, while the state is still that generation's.
  engine_state<G>* m_unwritten = nullptr;
  // Reused from one generation to the next (see run).
  engine_state<G> m_snapshot;
  std::string m_buffer;  ///< the encoded checkpoint
  std::future<void> m_pending;
};

}  // namespace gnp

#pragma once
// Stage `checkpoint`: writes RUN/checkpoints/gen-NNNNNN.json (see core/checkpoint.hpp) and
// RUN/best.json, the best individual so far. A resumed run continues with the next stage.
//
// The loop never encodes nor writes: the stage copies the state into a snapshot (reusing an
// earlier snapshot's memory, so the copy allocates next to nothing) and hands it to a writer
// thread, which encodes it (without a JSON document, core/checkpoint.hpp) and writes it while
// the next generations run. A failed write is reported at the next checkpoint or at the end.
// The bytes written do not depend on this overlap.
//
// With `checkpoint.every` N only generations divisible by N are written, and the last generation
// of a run (a stop criterion or a signal) always is: `finish` writes it when its generation was
// skipped. With `checkpoint.coalesce` (the default) a due generation is skipped while the writer
// is busy, unless `keep_every` keeps it: the next one due after the writer is done is written
// instead, the newest state; and with `min_interval` S, one is skipped too while less than S
// seconds have passed since the last one written, so that with generations of milliseconds the
// writer encodes a checkpoint a second, not one a generation, and takes next to no CPU from
// the evaluation. Kept generations queue instead of waiting: the writer takes all
// queued snapshots at once and writes them with one sync of the file system (`write_files_atomic`),
// so a fast run's history costs one sync per batch, not one per file. The loop waits only when
// the queue holds `max_pending_bytes` of snapshots (or 1,024 of them), which a disk slower than
// that for long would otherwise turn into unbounded memory. Which generations are written
// depends on timing; what each written one holds does not, and neither does anything the run
// computes. `coalesce: false` writes every due generation and keeps one write in flight, as the
// island model needs (each manifest names every island's checkpoint of a generation): the
// written set then depends only on the config, and runs compare file for file.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <ctime>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/stage.hpp"

namespace gnp {

checkpoint_policy checkpoint_policy_from(const nlohmann::json& config);

template <Genome G>
class checkpoint_stage final : public stage<G> {
 public:
  static constexpr std::size_t max_pending_bytes = std::size_t{256} << 20;
  static constexpr std::size_t max_pending_count = 1024;

  explicit checkpoint_stage(std::size_t resume_stage) : m_resume_stage(resume_stage) {}
  ~checkpoint_stage() override {
    // Queued checkpoints are still written (the writer drains the queue before it ends).
    {
      const std::lock_guard<std::mutex> lock(m_mutex);
      m_stopping = true;
    }
    m_wake.notify_all();
    if (m_writer.joinable()) m_writer.join();
  }

  void run(engine_state<G>& s) override {
    if (s.settings == nullptr || s.settings->dir.empty()) return;
    if (!m_policy) m_policy = checkpoint_policy_from(s.config);
    const bool due = s.generation % static_cast<std::uint64_t>(m_policy->every) == 0;
    const bool kept = m_policy->keep_every > 0 &&
                      s.generation % static_cast<std::uint64_t>(m_policy->keep_every) == 0;
    const auto now = std::chrono::steady_clock::now();
    const bool too_soon =
        m_policy->min_interval_s > 0 && m_last_handed &&
        std::chrono::duration<double>(now - *m_last_handed).count() < m_policy->min_interval_s;
    if (!due || (m_policy->coalesce && !kept && (too_soon || busy()))) {
      m_unwritten = &s;
      return;
    }
    m_unwritten = nullptr;
    m_last_handed = now;
    write(s);
  }

  void finish() override {
    if (m_unwritten != nullptr) {
      engine_state<G>& s = *m_unwritten;
      m_unwritten = nullptr;
      write(s);
    }
    wait_until([&] { return m_queue.empty() && !m_busy; });
  }

 private:
  struct snapshot {
    engine_state<G> state;
    /// The live state the run's constants (config, problem state) were copied from: they are
    /// fixed from the problem's prepare or restore on, so they are copied once per snapshot.
    const engine_state<G>* constants_of = nullptr;
    std::vector<std::pair<std::string, double>> stage_seconds;
    double elapsed_seconds = 0;
    long long written_at_unix = 0;
    std::filesystem::path dir;
    std::string bytes;  ///< the encoded checkpoint (the writer's)
    /// The constants encoded in the checkpoint's format, by the writer the first time it
    /// encodes this snapshot after they were copied; empty until then (an encoded config never
    /// is).
    checkpoint_constants constants;
  };

  bool busy() {
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_busy || !m_queue.empty();
  }

  /// Waits on the writer until `done` (checked under the lock) holds; rethrows its failure.
  template <class Pred>
  void wait_until(Pred done) {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_idle.wait(lock, [&] { return m_failure || done(); });
    if (m_failure) std::rethrow_exception(std::exchange(m_failure, nullptr));
  }

  void write(engine_state<G>& s) {
    if (m_policy->coalesce) {
      wait_until([&] {
        const std::size_t per = std::max<std::size_t>(m_last_bytes.load(), 1);
        return m_queue.size() <
               std::clamp<std::size_t>(max_pending_bytes / per, 1, max_pending_count);
      });
    } else {
      wait_until([&] { return m_queue.empty() && !m_busy; });
    }
    // The checkpoint names a length of stats.csv: those rows go into the file now, and the
    // writer puts the file on the disk before the checkpoint.
    if (s.stats_out != nullptr) s.stats_out->flush();
    std::unique_ptr<snapshot> snap;
    {
      const std::lock_guard<std::mutex> lock(m_mutex);
      if (!m_free.empty()) {
        snap = std::move(m_free.back());
        m_free.pop_back();
      }
    }
    if (!snap) snap = std::make_unique<snapshot>();
    engine_state<G>& c = snap->state;
    if (snap->constants_of != &s) {
      c.config = s.config;
      c.config_hash = s.config_hash;
      c.problem_state = s.problem_state;
      snap->constants_of = &s;
      snap->constants = {};
    }
    c.seed = s.seed;
    c.generation = s.generation;
    c.evaluations = s.evaluations;
    c.next_id = s.next_id;
    c.pop = s.pop;
    c.best = s.best;
    c.last_stats = s.last_stats;
    c.stats_csv_bytes = s.stats_csv_bytes;
    c.counters = s.counters;
    snap->stage_seconds = s.stage_seconds;
    snap->elapsed_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - s.started).count();
    snap->written_at_unix = static_cast<long long>(std::time(nullptr));
    snap->dir = s.settings->dir;
    {
      const std::lock_guard<std::mutex> lock(m_mutex);
      m_queue.push_back(std::move(snap));
      if (!m_writer.joinable()) m_writer = std::thread([this] { writer_main(); });
    }
    m_wake.notify_one();
  }

  void writer_main() {
    std::vector<std::unique_ptr<snapshot>> batch;
    std::unique_lock<std::mutex> lock(m_mutex);
    for (;;) {
      m_wake.wait(lock, [&] { return m_stopping || !m_queue.empty(); });
      if (m_queue.empty()) return;
      for (auto& q : m_queue)
        batch.push_back(std::move(q));
      m_queue.clear();
      m_busy = true;
      lock.unlock();
      std::exception_ptr failure;
      try {
        write_batch(batch);
      } catch (...) {
        failure = std::current_exception();
      }
      lock.lock();
      for (auto& b : batch)
        m_free.push_back(std::move(b));
      batch.clear();
      m_busy = false;
      if (failure && !m_failure) m_failure = failure;
      m_idle.notify_all();
    }
  }

  void write_batch(std::vector<std::unique_ptr<snapshot>>& batch) {
    const std::filesystem::path& dir = batch.front()->dir;
    std::vector<std::pair<std::uint64_t, const std::string*>> files;
    files.reserve(batch.size());
    for (auto& snap : batch) {
      nlohmann::json timing = nlohmann::json::object();
      for (const auto& [id, seconds] : snap->stage_seconds)
        timing["stage_seconds"][id] = seconds;
      timing["elapsed_seconds"] = snap->elapsed_seconds;
      timing["written_at_unix"] = snap->written_at_unix;
      if (snap->constants.config.empty())
        snap->constants = encode_checkpoint_constants(snap->state, m_policy->format);
      encode_checkpoint(snap->bytes, snap->state, m_resume_stage, timing, m_policy->format,
                        &snap->constants);
      m_last_bytes.store(snap->bytes.size());
      files.emplace_back(snap->state.generation, &snap->bytes);
    }
    // The checkpoints name lengths of stats.csv: its rows reach the disk first.
    sync_file(dir / "stats.csv");
    write_checkpoint_files(dir / "checkpoints", files, *m_policy);
    const engine_state<G>& newest = batch.back()->state;
    if (newest.best)
      write_file_atomic(dir / "best.json",
                        dump_pretty({{"generation", newest.generation},
                                     {"problem", newest.config.at("problem")},
                                     {"genome_kind", newest.config.at("genome").at("id")},
                                     {"individual", *newest.best}}));
  }

  std::size_t m_resume_stage;
  std::optional<checkpoint_policy> m_policy;  ///< the config's, read at the first run
  /// The state of the newest generation when its checkpoint was skipped: the engine calls
  /// finish right after this stage at a stop, while the state is still that generation's.
  engine_state<G>* m_unwritten = nullptr;
  /// When the newest written generation was handed to the writer (checkpoint.min_interval).
  std::optional<std::chrono::steady_clock::time_point> m_last_handed;

  std::mutex m_mutex;
  std::condition_variable m_wake;  ///< the writer: work or stop
  std::condition_variable m_idle;  ///< the loop: a batch is done
  std::deque<std::unique_ptr<snapshot>> m_queue;
  std::vector<std::unique_ptr<snapshot>> m_free;  ///< written snapshots, for reuse
  bool m_busy = false;
  bool m_stopping = false;
  std::exception_ptr m_failure;
  std::atomic<std::size_t> m_last_bytes{0};  ///< the newest encoded size
  std::thread m_writer;
};

}  // namespace gnp

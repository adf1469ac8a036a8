#pragma once
// The generation loop of one population.
//
// A generation runs the configured pipeline of stages in order. After the `checkpoint` stage the
// engine checks the stop criteria (generations, evaluation budget, target fitness, wall time)
// and stop requests from SIGINT/SIGTERM; a resumed run re-enters the pipeline right after the
// checkpoint stage, so the resumed and the uninterrupted runs execute the same stages on the
// same state and produce the same bytes.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/file_appender.hpp"
#include "core/progress.hpp"
#include "core/signals.hpp"
#include "core/stage.hpp"

namespace gnp {

/// Why a run stopped.
struct stop_reason {
  std::string what;
  int signal = 0;  ///< nonzero when a signal asked to stop
};

/// What the stop criteria look at, as one population sees it after its checkpoint stage. An
/// island model combines the votes of all islands (evaluations summed, best and elapsed time
/// maximised, the first signal kept) so that every island takes the same decision.
struct stop_vote {
  std::uint64_t generation = 0;
  std::uint64_t evaluations = 0;
  double best = std::numeric_limits<double>::quiet_NaN();  ///< best fitness so far; NaN: none
  double elapsed_seconds = 0;                              ///< wall time of this invocation
  int signal = 0;                                          ///< a pending SIGINT/SIGTERM, or 0
};

/// Turns one population's vote into the decision of all populations (a collective call: every
/// island calls it at the same point of the same generation). The identity for a plain run.
using stop_coordinator = std::function<stop_vote(const stop_vote& mine)>;

template <Genome G>
class engine {
 public:
  struct parts {
    std::unique_ptr<typename G::space_type> space;
    std::unique_ptr<problem<G>> prob;
    std::vector<std::unique_ptr<stage<G>>> stages;
    std::vector<std::string> stage_ids;
    std::size_t checkpoint_index = 0;
  };

  engine(const nlohmann::json& resolved, std::string config_hash, parts p) : m_parts(std::move(p)) {
    m_state.seed = resolved.at("seed").get<std::uint64_t>();
    m_state.space = m_parts.space.get();
    m_state.prob = m_parts.prob.get();
    m_state.problem_id = resolved.at("problem").at("id").get<std::string>();
    m_state.population_size = resolved.at("population_size").get<std::size_t>();
    m_state.config = resolved;
    m_state.config_hash = std::move(config_hash);
  }

  engine_state<G>& state() noexcept { return m_state; }
  /// The genome space, for binding its trained node models before a run (experiment_kind.hpp).
  typename G::space_type& space() noexcept { return *m_parts.space; }
  /// Makes every stop decision collective (island model); see stop_coordinator.
  void set_stop_coordinator(stop_coordinator c) { m_coordinator = std::move(c); }
  const engine_state<G>& state() const noexcept { return m_state; }

  /// A new run: prepares the problem, draws the initial population and runs until a stop.
  stop_reason run(const run_settings& settings, parallel_executor& executor) {
    begin(settings, executor);
    m_state.problem_state = m_parts.prob->prepare(m_state.seed);
    m_state.pop.clear();
    for (std::size_t i = 0; i < m_state.population_size; ++i) {
      rng r = rng::stream(m_state.seed, {0, i, tag("init")});
      individual<G> ind;
      ind.genome = m_state.space->random(r);
      ind.id = m_state.next_id++;
      m_state.pop.push_back(std::move(ind));
    }
    m_state.stats_csv_bytes = stats_csv_header().size();
    if (!settings.dir.empty()) {
      write_file_atomic(settings.dir / "stats.csv", stats_csv_header());
      write_file_atomic(settings.dir / "timing.csv", timing_header());
    }
    open_appenders();
    return loop(0);
  }

  /// Continues from a checkpoint document (hash already checked).
  stop_reason resume(const nlohmann::json& doc, const run_settings& settings,
                     parallel_executor& executor) {
    begin(settings, executor);
    std::string version1_stats_csv;
    const std::size_t start = restore_checkpoint(doc, m_state, &version1_stats_csv);
    m_parts.prob->restore(m_state.problem_state);
    if (!settings.dir.empty()) {
      // The checkpoint is the truth: rows of generations after it (from a run that went further
      // before its newer checkpoints were lost) are dropped.
      if (!version1_stats_csv.empty())
        write_file_atomic(settings.dir / "stats.csv", version1_stats_csv);
      else
        cut_stats_csv(settings.dir / "stats.csv", m_state.stats_csv_bytes, m_state.generation,
                      m_state.last_stats ? stats_csv_row(*m_state.last_stats) : std::string());
      if (!std::filesystem::exists(settings.dir / "timing.csv"))
        write_file_atomic(settings.dir / "timing.csv", timing_header());
    }
    open_appenders();
    if (auto done = should_stop(false)) {
      close_appenders();
      return *done;
    }
    return loop(start);
  }

 private:
  void begin(const run_settings& settings, parallel_executor& executor) {
    m_settings = settings;
    m_state.settings = &m_settings;
    m_state.executor = &executor;
    m_state.started = std::chrono::steady_clock::now();
    // The stop criteria are read once: the loop asks them every generation.
    const nlohmann::json& stop = m_state.config.at("stop");
    m_stop.generations = stop.at("generations").get<std::uint64_t>();
    m_stop.max_evaluations = stop.at("max_evaluations").get<std::uint64_t>();
    m_stop.target_fitness.reset();
    if (!stop.at("target_fitness").is_null())
      m_stop.target_fitness = stop.at("target_fitness").get<double>();
    m_stop.max_seconds = stop.at("max_seconds").get<double>();
    // One timing slot per distinct stage id (a pipeline may name an id twice: its times add).
    m_state.stage_seconds.clear();
    m_slot_of_stage.clear();
    for (const auto& id : m_parts.stage_ids) {
      std::size_t slot = 0;
      while (slot < m_state.stage_seconds.size() && m_state.stage_seconds[slot].first != id)
        ++slot;
      if (slot == m_state.stage_seconds.size()) m_state.stage_seconds.emplace_back(id, 0.0);
      m_slot_of_stage.push_back(slot);
    }
    m_progress.emplace("generation", m_stop.generations, settings.quiet);
  }

  void open_appenders() {
    if (m_settings.dir.empty()) return;
    m_stats_out = file_appender(m_settings.dir / "stats.csv");
    m_timing_out = file_appender(m_settings.dir / "timing.csv");
    m_state.stats_out = &m_stats_out;
  }

  /// Flushes both files; rethrows a write failure unless `quietly`.
  void close_appenders(bool quietly = false) {
    m_state.stats_out = nullptr;
    try {
      m_stats_out.close();
      m_timing_out.close();
    } catch (...) {
      if (!quietly) throw;
    }
  }

  std::string timing_header() const {
    std::string h = "generation";
    for (const auto& id : m_parts.stage_ids)
      h += "," + id + "_s";
    return h + ",total_s\n";
  }

  void write_timing_row() {
    if (!m_timing_out.is_open()) return;
    std::string& out = m_timing_out.buffer();
    char number[32];
    auto add = [&](double t) {
      // %g: the text an ostream gives a double by default, as the file always had.
      const int n = std::snprintf(number, sizeof number, ",%g", t);
      out.append(number, static_cast<std::size_t>(n));
    };
    out += std::to_string(m_state.generation);
    double total = 0;
    for (const std::size_t slot : m_slot_of_stage) {
      const double t = m_state.stage_seconds[slot].second;
      total += t;
      add(t);
    }
    add(total);
    out += '\n';
    m_timing_out.appended();
  }

  std::optional<stop_reason> should_stop(bool check_signal) const {
    stop_vote v;
    v.generation = m_state.generation;
    v.evaluations = m_state.evaluations;
    if (m_state.best) v.best = m_state.best->fitness;
    v.elapsed_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_state.started).count();
    v.signal = check_signal ? stop_signal() : 0;
    if (m_coordinator) v = m_coordinator(v);
    if (v.signal != 0) return stop_reason{"signal " + std::to_string(v.signal), v.signal};
    if (v.generation + 1 >= m_stop.generations) return stop_reason{"generation limit"};
    if (m_stop.max_evaluations > 0 && v.evaluations >= m_stop.max_evaluations)
      return stop_reason{"evaluation budget"};
    if (m_stop.target_fitness && !std::isnan(v.best) && v.best >= *m_stop.target_fitness)
      return stop_reason{"target fitness"};
    if (m_stop.max_seconds > 0 && v.elapsed_seconds >= m_stop.max_seconds)
      return stop_reason{"wall time"};
    return std::nullopt;
  }

  void report_progress() {
    if (!m_progress || !m_state.last_stats) return;
    const auto& h = *m_state.last_stats;
    char fields[160];
    std::snprintf(fields, sizeof fields, "best %.6g  mean %.6g", h.best, h.mean);
    m_progress->update(m_state.generation + 1, fields, m_state.evaluations, true);
  }

  stop_reason loop(std::size_t start) {
    try {
      return run_stages(start);
    } catch (...) {
      // The rows of the generations that ran stay readable beside the error.
      close_appenders(true);
      throw;
    }
  }

  stop_reason run_stages(std::size_t start) {
    std::size_t i = start;
    for (;;) {
      for (; i < m_parts.stages.size(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        m_parts.stages[i]->run(m_state);
        m_state.stage_seconds[m_slot_of_stage[i]].second +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (i == m_parts.checkpoint_index) {
          report_progress();
          if (auto reason = should_stop(true)) {
            for (auto& st : m_parts.stages)
              st->finish();
            write_timing_row();
            close_appenders();
            if (m_progress) m_progress->finish();
            return *reason;
          }
        }
      }
      write_timing_row();
      for (auto& entry : m_state.stage_seconds)
        entry.second = 0.0;
      ++m_state.generation;
      i = 0;
    }
  }

  struct stop_criteria {
    std::uint64_t generations = 0;
    std::uint64_t max_evaluations = 0;
    std::optional<double> target_fitness;
    double max_seconds = 0;
  };

  parts m_parts;
  // Declared before the state, whose pointer to the stats appender must not outlive it.
  file_appender m_stats_out;
  file_appender m_timing_out;
  std::vector<std::size_t> m_slot_of_stage;  ///< stage index -> its stage_seconds entry
  stop_criteria m_stop;
  engine_state<G> m_state;
  run_settings m_settings;
  std::optional<progress_line> m_progress;
  stop_coordinator m_coordinator;
};

}  // namespace gnp

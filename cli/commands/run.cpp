// `gnp run` and `gnp resume`.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/command.hpp"
#include "cli/run_support.hpp"
#include "control/model_store.hpp"
#include "core/after_run.hpp"
#include "core/checkpoint.hpp"
#include "core/error.hpp"
#include "core/experiment.hpp"
#include "core/islands/island_runner.hpp"
#include "core/islands/manifest.hpp"
#include "core/islands/mpi_link.hpp"
#include "core/json_io.hpp"
#include "core/run_lock.hpp"
#include "core/signals.hpp"
#include "soccer/run_directory.hpp"

namespace gnp::cli {
namespace {

struct run_options {
  std::string config;
  std::string out;
  int threads = 0;
  std::optional<long long> seed;
  std::optional<long long> generations;
  std::optional<long long> max_evaluations;
  std::string checkpoint_format;
  std::optional<long long> checkpoint_every;
  bool checkpoint_wait = false;
  std::optional<long long> islands;
  bool quiet = false;
};

run_request make_request(const std::filesystem::path& dir, int threads, bool quiet) {
  if (threads < 0) throw input_error("--threads", "must be >= 0, got " + std::to_string(threads));
  run_request r;
  r.settings.dir = dir;
  r.settings.quiet = quiet;
  r.threads = threads;
  return r;
}

// Under mpirun every rank runs one island. Bad input is reported by rank 0 alone (every rank
// finds the same problem); any other failure ends the whole job with MPI_Abort. Rank 0 prints
// before MPI_Finalize, which every rank waits in: once a rank has exited with status 2, mpirun
// ends the others at any moment, and a message printed after Finalize could be lost.
template <class F>
int on_every_rank(const mpi_session& session, F&& body) {
  try {
    return body();
  } catch (const input_error& e) {
    if (session.rank() == 0) std::cerr << "gnp: error: " << e.what() << std::endl;
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "gnp: failed: island " << session.rank() << ": " << e.what() << "\n";
    mpi_session::abort(exit_failure);
  }
}

std::string mpi_command(const std::string& what, const std::filesystem::path& dir,
                        std::size_t ranks) {
  return "mpirun -np " + std::to_string(ranks) + " gnp " + what + " " + dir.string();
}

std::string mpi_resume_command(const std::filesystem::path& dir, std::size_t ranks) {
  return mpi_command("resume", dir, ranks);
}

// The after-run steps (tests of the best) follow a run that a stop criterion ended.
int finish_run(int status, const nlohmann::json& resolved, const run_request& request) {
  if (status != 0 || resolved.contains("islands")) return status;
  run_after_run_steps(
      {request.settings.dir, resolved, request.threads, request.settings.quiet, std::cout});
  return status;
}

/// Sets raw[section][key] for a flag; a section that is there but no object is the file's error,
/// reported as resolving it would (the flag cannot be applied to it).
void override_field(nlohmann::json& raw, const char* section, const char* key,
                    const nlohmann::json& value, const std::string& where) {
  if (raw.contains(section) && !raw.at(section).is_null() && !raw.at(section).is_object())
    throw input_error(where + ": " + section,
                      std::string("must be an object, got ") + raw.at(section).type_name());
  raw[section][key] = value;
}

int run(const run_options& o) {
  nlohmann::json raw = load_config(o.config);
  const std::string where = o.config.empty() ? embedded_default_config_name() : o.config;
  if (!raw.is_object()) throw input_error(where, "a config must be a JSON object");
  // Flags override the file; they are checked like any other field of the config.
  if (o.seed) raw["seed"] = *o.seed;
  if (o.generations) override_field(raw, "stop", "generations", *o.generations, where);
  if (o.max_evaluations) override_field(raw, "stop", "max_evaluations", *o.max_evaluations, where);
  if (!o.checkpoint_format.empty())
    override_field(raw, "checkpoint", "format", o.checkpoint_format, where);
  if (o.checkpoint_every) override_field(raw, "checkpoint", "every", *o.checkpoint_every, where);
  if (o.checkpoint_wait) override_field(raw, "checkpoint", "coalesce", false, where);
  if (o.islands) {
    if (*o.islands < 1)
      throw input_error("--islands", "must be >= 1, got " + std::to_string(*o.islands));
    override_field(raw, "islands", "count", *o.islands, where);
  }
  std::optional<mpi_session> session;
  if (launched_by_mpi()) {
    session.emplace();
    // One island per rank unless the config or --islands says how many.
    if (!raw.contains("islands") || !raw["islands"].is_object() ||
        !raw["islands"].contains("count"))
      raw["islands"]["count"] = session->size();
  }
  const nlohmann::json resolved = resolve_config_from(raw, where);
  // Built once before any directory exists, so a config the factories refuse leaves none.
  (void)make_experiment(resolved);

  const std::filesystem::path dir =
      o.out.empty() ? default_run_directory() : std::filesystem::path(o.out);
  run_request request = make_request(dir, o.threads, o.quiet);
  // The node models the config names are trained into the run directory when the run starts
  // (island runs here; the others in soccer::run_or_resume), never while it is resolved.
  control::model_store models(dir / "models",
                              o.quiet || (session && session->rank() != 0) ? nullptr : &std::cerr);
  if (session) {
    request.models = &models;
    return on_every_rank(*session, [&] {
      const auto count = resolved.at("islands").at("count").get<std::size_t>();
      if (count != session->size())
        throw input_error(where + ": islands.count",
                          "is " + std::to_string(count) + " but mpirun started " +
                              std::to_string(session->size()) + " ranks (one island per rank)");
      const auto link = session->link(resolved.at("islands").at("timeout_seconds").get<double>());
      // Rank 0 locks and prepares the directory, holding the lock for the whole run; every rank
      // learns whether that worked.
      std::string problem;
      std::optional<run_lock> lock;
      if (session->rank() == 0) {
        try {
          lock.emplace(dir, mpi_command("run --out", dir, session->size()));
          soccer::prepare_run_directory(dir);
          write_file_atomic(dir / "config.json", dump_pretty(resolved));
          if (!o.quiet)
            std::cerr << "gnp: run directory " << dir.string() << " (" << count << " islands on "
                      << count << " MPI ranks)\n";
        } catch (const input_error& e) {
          problem = e.what();  // already names --out
        }
      }
      const auto status = link->all_gather(problem);
      if (!status[0].empty()) throw input_error("", status[0]);
      install_stop_handlers();
      return run_linked_island(resolved, request, *link, nullptr,
                               mpi_resume_command(dir, session->size()));
    });
  }
  install_stop_handlers();
  if (resolved.contains("islands")) {
    const run_lock lock(dir, "gnp run --out " + dir.string());
    soccer::prepare_run_directory(dir);
    write_file_atomic(dir / "config.json", dump_pretty(resolved));
    if (!o.quiet) std::cerr << "gnp: run directory " << dir.string() << "\n";
    request.models = &models;
    return run_islands_in_process(resolved, request);
  }
  soccer::run_or_resume_options start;
  start.start = soccer::run_start::fresh;
  start.log = o.quiet ? nullptr : &std::cerr;
  start.warnings = &std::cerr;
  return finish_run(soccer::run_or_resume(resolved, request, start), resolved, request);
}

struct resume_options {
  std::string dir;
  int threads = 0;
  std::optional<long long> generations;
  std::optional<long long> max_evaluations;
  std::optional<long long> islands;
  bool quiet = false;
};

int resume(const resume_options& o) {
  const std::filesystem::path dir = o.dir;
  const std::filesystem::path config_file = dir / "config.json";
  if (!std::filesystem::exists(config_file))
    throw input_error(dir.string(), "not a run directory (no config.json)");
  nlohmann::json raw = read_json_file(config_file);
  if (!raw.is_object()) throw input_error(config_file.string(), "a config must be a JSON object");
  const bool changed = o.generations.has_value() || o.max_evaluations.has_value();
  if (o.generations)
    override_field(raw, "stop", "generations", *o.generations, config_file.string());
  if (o.max_evaluations)
    override_field(raw, "stop", "max_evaluations", *o.max_evaluations, config_file.string());
  const nlohmann::json resolved = resolve_config_from(raw, config_file.string());
  const std::string hash = config_identity_hash(resolved);
  run_request request = make_request(dir, o.threads, o.quiet);
  // The run's node models are in its directory; a missing one is trained again there (island
  // runs here; the others in soccer::run_or_resume).
  control::model_store models(dir / "models", o.quiet ? nullptr : &std::cerr);

  if (launched_by_mpi()) {
    mpi_session session;
    request.models = &models;
    return on_every_rank(session, [&] {
      if (!resolved.contains("islands"))
        throw input_error(dir.string(), "is not an island run; resume it without mpirun");
      const auto count = resolved.at("islands").at("count").get<std::size_t>();
      if (count != session.size())
        throw input_error(dir.string(),
                          "the run has " + std::to_string(count) +
                              " islands; it cannot resume on " + std::to_string(session.size()) +
                              " MPI ranks (use mpirun -np " + std::to_string(count) + ")");
      const auto point =
          find_resume_point(dir, count, hash, session.rank() == 0 ? &std::cerr : nullptr);
      const auto link = session.link(resolved.at("islands").at("timeout_seconds").get<double>());
      // Rank 0 locks the directory for the whole run, as `gnp resume` does; every rank learns
      // whether it could, and has read the manifest before rank 0 may rewrite config.json.
      std::string problem;
      std::optional<run_lock> lock;
      if (session.rank() == 0) {
        try {
          lock.emplace(dir, mpi_command("resume", dir, session.size()));
        } catch (const input_error& e) {
          problem = e.what();
        }
      }
      const auto status = link->all_gather(problem);
      if (!status[0].empty()) throw input_error("", status[0]);
      if (session.rank() == 0 && changed) write_file_atomic(config_file, dump_pretty(resolved));
      if (session.rank() == 0 && !o.quiet)
        std::cerr << "gnp: resuming " << dir.string() << " (" << count
                  << " islands on MPI ranks) from " << point.manifest.filename().string() << "\n";
      install_stop_handlers();
      return run_linked_island(resolved, request, *link, &point.documents.at(session.rank()),
                               mpi_resume_command(dir, session.size()));
    });
  }
  if (resolved.contains("islands")) {
    const std::size_t asked = o.islands ? static_cast<std::size_t>(std::max(0LL, *o.islands)) : 0;
    if (o.islands && *o.islands < 1)
      throw input_error("--islands", "must be >= 1, got " + std::to_string(*o.islands));
    const auto count = resolved.at("islands").at("count").get<std::size_t>();
    if (o.islands && static_cast<std::size_t>(*o.islands) != count)
      throw input_error("--islands",
                        "the run in " + dir.string() + " has " + std::to_string(count) +
                            " islands; it cannot resume with " + std::to_string(*o.islands));
    if (changed) {
      // Check before rewriting config.json that the run can resume at all.
      find_resume_point(dir, resolved.at("islands").at("count").get<std::size_t>(), hash, nullptr);
      write_file_atomic(config_file, dump_pretty(resolved));
    }
    const run_lock lock(dir, "gnp resume " + dir.string());
    install_stop_handlers();
    request.models = &models;
    return resume_islands_in_process(resolved, request, asked);
  }
  if (o.islands) throw input_error("--islands", "the run in " + dir.string() + " has no islands");

  install_stop_handlers();
  soccer::run_or_resume_options start;
  start.start = soccer::run_start::resume;
  start.rewrite_config = changed;
  start.log = o.quiet ? nullptr : &std::cerr;
  start.warnings = &std::cerr;
  return finish_run(soccer::run_or_resume(resolved, request, start), resolved, request);
}

[[maybe_unused]] const bool run_registered = [] {
  add_command({"run", "Run an evolution (the flagship experiment when no --config is given)", 10,
               [](CLI::App& app) -> action {
                 auto o = std::make_shared<run_options>();
                 app.add_option("--config", o->config, "experiment config (JSON)");
                 app.add_option("--out", o->out, "run directory (default runs/run-DATE-TIME)");
                 app.add_option("--threads", o->threads, "evaluation threads (0: all cores)");
                 app.add_option("--seed", o->seed, "override the config's seed");
                 app.add_option("--generations", o->generations, "override stop.generations");
                 app.add_option("--max-evaluations", o->max_evaluations,
                                "override stop.max_evaluations");
                 app.add_option("--checkpoint-format", o->checkpoint_format,
                                "json or cbor (overrides checkpoint.format)");
                 app.add_option("--checkpoint-every", o->checkpoint_every,
                                "write the checkpoint of every N-th generation and the last "
                                "(overrides checkpoint.every)");
                 app.add_flag("--checkpoint-wait", o->checkpoint_wait,
                              "write every due checkpoint, waiting for the previous write "
                              "(sets checkpoint.coalesce to false)");
                 app.add_option("--islands", o->islands,
                                "island model with K islands in this process (sets "
                                "islands.count); under mpirun, one island per rank");
                 app.add_flag("--quiet,-q", o->quiet, "no progress line or messages");
                 return [o] { return run(*o); };
               }});
  add_command({"resume", "Continue a run from its newest valid checkpoint", 11,
               [](CLI::App& app) -> action {
                 auto o = std::make_shared<resume_options>();
                 app.add_option("dir", o->dir, "run directory")->required();
                 app.add_option("--threads", o->threads, "evaluation threads (0: all cores)");
                 app.add_option("--generations", o->generations, "new total number of generations");
                 app.add_option("--max-evaluations", o->max_evaluations, "new evaluation budget");
                 app.add_option("--islands", o->islands,
                                "island count of the run (checked; a run keeps its count)");
                 app.add_flag("--quiet,-q", o->quiet, "no progress line or messages");
                 return [o] { return resume(*o); };
               }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli

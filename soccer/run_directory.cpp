#include "soccer/run_directory.hpp"

#include <optional>
#include <ostream>

#include "core/checkpoint.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/run_lock.hpp"

namespace gnp::soccer {

namespace fs = std::filesystem;

void prepare_run_directory(const fs::path& dir) {
  if (fs::exists(dir / "config.json") || fs::exists(dir / "checkpoints"))
    throw input_error("--out", dir.string() +
                                   " already holds a run; continue it with `gnp resume " +
                                   dir.string() + "` or choose another directory");
  std::error_code ec;
  fs::create_directories(dir / "checkpoints", ec);
  if (ec) throw input_error("--out", "cannot create " + dir.string() + ": " + ec.message());
}

bool use_newest_checkpoint(const fs::path& run_dir, const std::string& config_hash, bool set_aside,
                           std::ostream* warnings,
                           const std::function<void(const nlohmann::json&, const fs::path&)>& use) {
  // The run's config.json is the resolved config its checkpoints were hashed from. A later gnp
  // may resolve it to another form (a parameter read in a newer shape, gnp_space::upgrade_params)
  // and so to another hash; the checkpoints still belong to the config.json beside them.
  std::string stored_hash;
  try {
    stored_hash = config_identity_hash(read_json_file(run_dir / "config.json"));
  } catch (const std::exception&) {
    stored_hash.clear();
  }
  const auto candidates = list_checkpoints(run_dir / "checkpoints");
  for (auto it = candidates.rbegin(); it != candidates.rend(); ++it) {
    const fs::path& file = it->second;
    try {
      use(read_checkpoint_document(file, config_hash, stored_hash), file);
      return true;
    } catch (const corrupt_checkpoint& e) {
      if (!set_aside) continue;
      fs::path aside = file;
      aside += ".corrupt";
      fs::rename(file, aside);
      if (warnings != nullptr)
        *warnings << "gnp: skipping " << file.string() << ": " << e.what() << " (kept as "
                  << aside.filename().string() << ")\n";
    }
  }
  return false;
}

namespace {

std::string lock_command(const fs::path& dir, run_start start) {
  return (start == run_start::fresh ? "gnp run --out " : "gnp resume ") + dir.string();
}

/// `lock`: empty when the caller holds no lock on the directory yet.
int start_fresh(const nlohmann::json& resolved, const run_request& request,
                const run_or_resume_options& o, std::optional<run_lock>& lock) {
  const fs::path& dir = request.settings.dir;
  // Built before anything is written, so a config the factories refuse leaves no directory.
  auto exp = make_experiment(resolved);
  if (!lock) lock.emplace(dir, lock_command(dir, o.start));
  if (o.start == run_start::fresh) {
    prepare_run_directory(dir);
  } else {
    std::error_code ec;
    fs::create_directories(dir / "checkpoints", ec);
    if (ec) throw input_error(dir.string(), "cannot create the run directory: " + ec.message());
  }
  write_file_atomic(dir / "config.json", dump_pretty(resolved));
  if (o.log != nullptr) *o.log << "gnp: run directory " << dir.string() << "\n";
  control::model_store models(dir / "models", o.log, request.models);
  run_request req = request;
  req.models = &models;
  return exp->run(req);
}

// Temporary files a write left when it failed half-way (a full disk, a kill during the write):
// they are nobody's, and on a full disk they are what keeps the next write failing.
void remove_leftover_temporaries(const fs::path& dir) {
  for (const fs::path& d : {dir, dir / "checkpoints"}) {
    std::error_code ec;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
      if (is_atomic_write_temporary(it->path().filename().string()) && it->is_regular_file(ec))
        fs::remove(it->path(), ec);
    }
  }
}

}  // namespace

int run_or_resume(const nlohmann::json& resolved, const run_request& request,
                  const run_or_resume_options& o) {
  const fs::path& dir = request.settings.dir;
  std::optional<run_lock> lock;
  if (o.start == run_start::fresh) return start_fresh(resolved, request, o, lock);
  if (!fs::exists(dir / "config.json")) {
    if (o.start == run_start::resume)
      throw input_error(dir.string(), "not a run directory (no config.json)");
    return start_fresh(resolved, request, o, lock);
  }
  lock.emplace(dir, lock_command(dir, o.start));
  remove_leftover_temporaries(dir);
  int status = 0;
  const bool resumed =
      use_newest_checkpoint(dir, config_identity_hash(resolved), true, o.warnings,
                            [&](const nlohmann::json& doc, const fs::path& file) {
                              // A new experiment for every attempt: a checkpoint refused half-way
                              // through restoring leaves nothing behind for the next one.
                              auto exp = make_experiment(resolved);
                              if (o.rewrite_config)
                                write_file_atomic(dir / "config.json", dump_pretty(resolved));
                              if (o.log != nullptr)
                                *o.log << "gnp: resuming " << dir.string() << " from "
                                       << file.filename().string() << "\n";
                              control::model_store models(dir / "models", o.log, request.models);
                              run_request req = request;
                              req.models = &models;
                              status = exp->resume(doc, req);
                            });
  if (resumed) return status;
  // Killed before its first checkpoint, or every checkpoint set aside: nothing to continue, so
  // the run starts again from generation 0 where it is (config.json, stats.csv and best.json are
  // written anew; the node models it trained are kept).
  if (o.warnings != nullptr && o.start == run_start::resume)
    *o.warnings << "gnp: " << (dir / "checkpoints").string()
                << " holds no valid checkpoint; starting the run again from generation 0\n";
  run_or_resume_options again = o;
  again.start = run_start::resume_or_fresh;
  return start_fresh(resolved, request, again, lock);
}

soccer_experiment load_soccer_experiment(const nlohmann::json& config, const std::string& where,
                                         model_source& models) {
  soccer_experiment x;
  try {
    x.config = resolve_config(config);
    if (x.config.at("genome").at("id") != "gnp")
      throw input_error("genome.id",
                        "not a gnp experiment: " + x.config.at("genome").at("id").dump());
    x.space = std::make_unique<evo::gnp_space>(x.config.at("genome").at("params"));
    x.space->bind_models(models);
    x.owner =
        problem_registry<evo::gnp_genome>().create(x.config.at("problem"), "problem", *x.space);
    x.soccer = dynamic_cast<const soccer_problem*>(x.owner.get());
    if (x.soccer == nullptr)
      throw input_error("problem.id",
                        "not the soccer problem: " + x.config.at("problem").at("id").dump());
  } catch (const input_error& e) {
    // `where` is a file: `FILE: field`, never `FILE.field`.
    throw e.in_file(where);
  }
  return x;
}

soccer_experiment load_run_experiment(const fs::path& run_dir, std::ostream* log) {
  const auto file = run_dir / "config.json";
  if (!fs::exists(file))
    throw input_error(run_dir.string(), "not a run directory (no config.json)");
  // Trained node models come from the run's own directory, as when the run made them.
  auto models = std::make_unique<control::model_store>(run_dir / "models", log);
  soccer_experiment x = load_soccer_experiment(read_json_file(file), file.string(), *models);
  x.models = std::move(models);
  return x;
}

run_population load_newest_population(const soccer_experiment& x, const fs::path& run_dir) {
  run_population out;
  const bool found =
      use_newest_checkpoint(run_dir, config_identity_hash(x.config), false, nullptr,
                            [&](const nlohmann::json& doc, const fs::path& file) {
                              out.checkpoint = file;
                              out.generation = doc.at("generation").get<std::uint64_t>();
                              try {
                                for (const auto& j : doc.at("population"))
                                  out.pop.push_back(j.get<individual<evo::gnp_genome>>());
                              } catch (const input_error& e) {
                                throw e.nested(file.string() + ": population");
                              }
                            });
  if (!found) throw input_error((run_dir / "checkpoints").string(), "no valid checkpoint");
  out.order = ranking(out.pop);
  return out;
}

}  // namespace gnp::soccer

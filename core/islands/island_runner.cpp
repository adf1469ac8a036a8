#include "core/islands/island_runner.hpp"

#include <cstdint>
#include <exception>
#include <iostream>
#include <thread>

#include "core/error.hpp"
#include "core/islands/in_process_link.hpp"
#include "core/islands/island_config.hpp"
#include "core/islands/island_coordinator.hpp"
#include "core/islands/island_hooks.hpp"
#include "core/islands/manifest.hpp"
#include "core/json_io.hpp"

namespace gnp {

namespace {

struct island_outcome {
  island_result own;
  stop_vote total;  ///< evaluations summed, best maximised over islands
};

island_outcome drive_island(experiment& exp, island_link& link, const nlohmann::json& resolved,
                            const run_request& request, const nlohmann::json* checkpoint) {
  const std::size_t i = link.index();
  run_request req = request;
  req.settings.dir = island_directory(request.settings.dir, i);
  req.settings.quiet = request.settings.quiet || i != 0;
  std::filesystem::create_directories(req.settings.dir / "checkpoints");
  island_coordinator coordinator(link, request.settings.dir, config_identity_hash(resolved),
                                 resolved.at("checkpoint").at("format").get<std::string>());
  island_hooks hooks;
  hooks.link = &link;
  hooks.seed = island_seed(resolved.at("seed").get<std::uint64_t>(), i);
  hooks.first_id = island_first_id(i);
  hooks.coordinate = [&coordinator](const stop_vote& v) { return coordinator.coordinate(v); };
  island_outcome out;
  out.own = checkpoint ? exp.resume_island(*checkpoint, req, hooks) : exp.run_island(req, hooks);
  stop_vote mine;
  mine.generation = out.own.generation;
  mine.evaluations = out.own.evaluations;
  mine.best = out.own.best;
  out.total = coordinator.finish(mine);
  return out;
}

int report(const island_outcome& o, std::size_t islands, const run_request& request,
           const std::string& resume_command) {
  const int signal = o.own.why.signal;
  if (signal != 0) {
    std::cerr << "gnp: stopped by " << o.own.why.what << " after generation " << o.own.generation
              << " on all " << islands
              << " islands; checkpoints written. Resume with: " << resume_command << "\n";
    return 128 + signal;
  }
  if (!request.settings.quiet)
    std::cerr << "gnp: finished (" << o.own.why.what << ") at generation " << o.own.generation
              << ", " << o.total.evaluations << " evaluations on " << islands
              << " islands, best fitness " << format_double(o.total.best) << "\n";
  return 0;
}

int run_threads(const nlohmann::json& resolved, const run_request& request,
                const std::vector<nlohmann::json>* documents) {
  const island_config c = island_config::from_json(resolved.at("islands"));
  std::vector<std::unique_ptr<experiment>> exps;
  for (std::size_t i = 0; i < c.count; ++i)
    exps.push_back(make_experiment(resolved));
  in_process_hub hub(c.count, std::chrono::duration<double>(c.timeout_seconds));
  std::vector<in_process_link> links;
  links.reserve(c.count);
  for (std::size_t i = 0; i < c.count; ++i)
    links.emplace_back(hub, i);
  std::vector<island_outcome> outcomes(c.count);
  std::vector<std::exception_ptr> errors(c.count);
  // One byte per island: each thread writes its own element, and std::vector<bool> packs
  // neighbours into one word, which would make those writes a data race.
  std::vector<std::uint8_t> secondary(c.count, 0);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < c.count; ++i)
    threads.emplace_back([&, i] {
      try {
        outcomes[i] = drive_island(*exps[i], links[i], resolved, request,
                                   documents ? &(*documents)[i] : nullptr);
      } catch (const island_failure& e) {
        // Usually the echo of another island's failure; reported only if nothing else was.
        errors[i] = std::current_exception();
        secondary[i] = 1;
        hub.abort(e.what());
      } catch (const std::exception& e) {
        errors[i] = std::current_exception();
        hub.abort("island " + std::to_string(i) + " failed: " + e.what());
      } catch (...) {
        errors[i] = std::current_exception();
        hub.abort("island " + std::to_string(i) + " failed");
      }
    });
  for (auto& t : threads)
    t.join();
  for (std::size_t i = 0; i < c.count; ++i)
    if (errors[i] && !secondary[i]) std::rethrow_exception(errors[i]);
  for (std::size_t i = 0; i < c.count; ++i)
    if (errors[i]) std::rethrow_exception(errors[i]);
  return report(outcomes[0], c.count, request,
                request.settings.command + " resume " + request.settings.dir.string());
}

}  // namespace

int run_islands_in_process(const nlohmann::json& resolved, const run_request& request) {
  return run_threads(resolved, request, nullptr);
}

int resume_islands_in_process(const nlohmann::json& resolved, const run_request& request,
                              std::size_t islands) {
  const auto count = resolved.at("islands").at("count").get<std::size_t>();
  if (islands != 0 && islands != count)
    throw input_error("--islands", "the run in " + request.settings.dir.string() + " has " +
                                       std::to_string(count) + " islands; it cannot resume with " +
                                       std::to_string(islands));
  const auto point =
      find_resume_point(request.settings.dir, count, config_identity_hash(resolved), &std::cerr);
  if (!request.settings.quiet)
    std::cerr << "gnp: resuming " << request.settings.dir.string() << " (" << count
              << " islands) from " << point.manifest.filename().string() << "\n";
  return run_threads(resolved, request, &point.documents);
}

int run_linked_island(const nlohmann::json& resolved, const run_request& request, island_link& link,
                      const nlohmann::json* checkpoint, const std::string& resume_command) {
  const island_outcome o =
      drive_island(*make_experiment(resolved), link, resolved, request, checkpoint);
  if (link.index() != 0) return o.own.why.signal != 0 ? 128 + o.own.why.signal : 0;
  return report(o, link.count(), request, resume_command);
}

}  // namespace gnp

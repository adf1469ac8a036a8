// `gnp compare --config FILE --out DIR [--seeds S] [--threads N] [--quick] [--quiet]`: the
// experiment suite (compare/): every method over the seeds, tested on the same starts,
// summarised with 95% confidence intervals and significance tests in DIR/summary.csv,
// comparisons.csv, summary.json and README.md. Finished method-seeds are kept, so an interrupted
// suite continues where it stopped.

#include <iostream>
#include <memory>
#include <optional>

#include "cli/command.hpp"
#include "compare/compare_config.hpp"
#include "compare/run.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/signals.hpp"

namespace gnp::cli {
namespace {

struct compare_options {
  std::string config = "configs/compare.json";
  std::string out;
  std::optional<long long> seeds;
  int threads = 0;
  bool quick = false;
  bool quiet = false;
};

int compare(const compare_options& o) {
  if (o.out.empty()) throw input_error("--out", "is required: the report directory");
  if (o.threads < 0)
    throw input_error("--threads", "must be >= 0, got " + std::to_string(o.threads));
  gnp::compare::compare_config config =
      gnp::compare::compare_config::from_json(read_json_file(o.config), o.config);
  if (o.seeds) config.set_seed_count(*o.seeds);
  if (o.quick) config = config.with_quick();

  gnp::compare::compare_options run;
  run.out = o.out;
  run.threads = o.threads;
  run.quiet = o.quiet;
  // The command as the README shows it: everything that changes the numbers, not --threads.
  run.command = "gnp compare --config " + o.config + " --out " + o.out +
                (o.seeds ? " --seeds " + std::to_string(*o.seeds) : "") +
                (o.quick ? " --quick" : "");
  install_stop_handlers();
  const int status = gnp::compare::run_compare(config, run, std::cerr);
  if (status == 0) std::cout << "report written to " << o.out << "/README.md\n";
  return status;
}

[[maybe_unused]] const bool compare_registered = [] {
  add_command({"compare", "Run every method over seeds on the same tests and write a report", 60,
               [](CLI::App& app) -> action {
                 auto o = std::make_shared<compare_options>();
                 app.add_option("--config", o->config,
                                "suite config (default configs/compare.json)");
                 app.add_option("--out", o->out, "report directory")->required();
                 app.add_option("--seeds", o->seeds, "seeds 1..S (overrides the config's seeds)");
                 app.add_option("--threads", o->threads, "threads (0: all cores)");
                 app.add_flag("--quick", o->quick,
                              "the config's quick profile: shrunk budgets, a smoke test");
                 app.add_flag("--quiet,-q", o->quiet, "no progress messages");
                 return [o] { return compare(*o); };
               }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli

// `gnp bench --suite ID [--threads LIST] [--json FILE]`.

#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command.hpp"
#include "core/bench_suite.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"

namespace gnp::cli {
namespace {

struct bench_cli_options {
  std::string suite;
  std::vector<int> threads;
  std::string json;
  bool quick = false;
  int repetitions = 5;
};

int bench(const bench_cli_options& o) {
  const bench_suite* chosen = nullptr;
  std::string known;
  for (const auto& s : bench_suites()) {
    known += (known.empty() ? "" : ", ") + s.id;
    if (s.id == o.suite) chosen = &s;
  }
  if (chosen == nullptr)
    throw input_error("--suite", "unknown suite '" + o.suite + "'; known: " + known);
  for (const int t : o.threads)
    if (t < 1)
      throw input_error("--threads", "thread counts must be >= 1, got " + std::to_string(t));
  if (o.repetitions < 1) throw input_error("--repetitions", "must be >= 1");
  bench_options opts;
  opts.threads = o.threads;
  opts.quick = o.quick;
  opts.repetitions = o.repetitions;
  std::cout << "gnp bench --suite " << chosen->id << ": " << chosen->doc << "\n\n";
  nlohmann::json result = chosen->run(opts, std::cout);
  std::cout.flush();
  if (!o.json.empty()) {
    nlohmann::json doc = {{"suite", chosen->id},
                          {"machine", machine_info()},
                          {"quick", o.quick},
                          {"results", result}};
    write_file_atomic(o.json, dump_pretty(doc));
    std::cout << "\nwrote " << o.json << "\n";
  }
  return exit_ok;
}

[[maybe_unused]] const bool bench_registered = [] {
  add_command({"bench", "Measure throughput (suites: framework, sim, fuzzy, evolution, ...)", 70,
               [](CLI::App& app) -> action {
                 auto o = std::make_shared<bench_cli_options>();
                 app.add_option("--suite", o->suite, "which suite")->required();
                 app.add_option("--threads", o->threads, "thread counts to measure, e.g. 1,2")
                     ->delimiter(',');
                 app.add_option("--json", o->json, "also write the figures to this file");
                 app.add_option("--repetitions", o->repetitions, "repeats per measurement");
                 app.add_flag("--quick", o->quick, "a short smoke profile");
                 return [o] { return bench(*o); };
               }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli

// `gnp train --config FILE --out FILE [--runs R] [--threads N]`
//
// Trains a learning controller (RL with fuzzified input or Fuzzy-RL) as the config says (see
// control/trainer.hpp) and writes the model (control/model.hpp) to --out and the learning curve
// next to it (`NAME.curve.csv` for `--out NAME.json`). With --runs R it trains R independent
// seeds (seed, seed + 1, ...) in parallel: the curve file then holds their mean and spread per
// window and --out the model of the first seed; the model's `training.runs` lists every run's
// curve summary. Output bytes depend only on the config and R, never on --threads.

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "control/trainer.hpp"
#include "core/document_seal.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"

namespace gnp::cli {
namespace {

struct train_options {
  std::string config;
  std::string out;
  long long runs = 1;
  int threads = 0;
};

std::filesystem::path curve_path(const std::filesystem::path& out) {
  std::filesystem::path p = out;
  if (p.extension() == ".json") p.replace_extension();
  p += ".curve.csv";
  return p;
}

int run_train(const train_options& o) {
  if (o.runs < 1) throw input_error("--runs", "must be >= 1, got " + std::to_string(o.runs));
  if (o.threads < 0)
    throw input_error("--threads", "must be >= 0, got " + std::to_string(o.threads));
  const control::train_config config = [&] {
    const nlohmann::json j = read_json_file(o.config);
    try {
      return control::train_config::from_json(j);
    } catch (const input_error& e) {
      throw input_error(o.config, e.what());
    }
  }();

  std::vector<control::train_result> runs =
      control::train_runs(config, static_cast<std::size_t>(o.runs), o.threads);

  nlohmann::json model = runs.front().model;
  if (runs.size() > 1) {
    nlohmann::json summary = nlohmann::json::array();
    for (const auto& r : runs)
      summary.push_back({{"seed", r.seed}, {"curve", r.model.at("training").at("curve")}});
    model["training"]["runs"] = std::move(summary);
    seal_document(model);
  }
  const std::filesystem::path out(o.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  write_file_atomic(out, dump_pretty(model));
  const std::filesystem::path curve = curve_path(out);
  write_file_atomic(curve, control::curve_csv(runs));

  const nlohmann::json& c = runs.front().model.at("training").at("curve");
  std::cout << "trained " << config.controller.at("id").get<std::string>() << ": " << config.steps
            << " steps, " << runs.front().episodes << " episodes, " << runs.size() << " run"
            << (runs.size() == 1 ? "" : "s") << "\n";
  if (!c.is_null()) {
    for (const char* part : {"first_quarter", "last_quarter"}) {
      const auto& q = c.at(part);
      std::cout << "  " << part << " per " << c.at("window_steps") << " steps: |angle| "
                << format_double(q.at("mean_abs_ball_angle_deg").get<double>()) << " deg, close "
                << format_double(q.at("close_to_wall_steps").get<double>()) << ", balls "
                << format_double(q.at("balls_reached").get<double>()) << "\n";
    }
  }
  std::cout << "model written to " << out.string() << ", curve to " << curve.string() << "\n";
  return exit_ok;
}

[[maybe_unused]] const bool train_registered = [] {
  add_command({"train", "Train an RL or Fuzzy-RL controller and write its model", 35,
               [](CLI::App& app) -> action {
                 auto o = std::make_shared<train_options>();
                 app.add_option("--config", o->config, "training config (JSON)")->required();
                 app.add_option("--out", o->out, "model file to write (JSON)")->required();
                 app.add_option("--runs", o->runs, "independent seeds to train (default 1)");
                 app.add_option("--threads", o->threads, "threads (default 0: all cores)");
                 return [o] { return run_train(*o); };
               }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli

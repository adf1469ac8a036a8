#include <cstdio>
#include <exception>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "gnp: Genetic Network Programming with fuzzy logic and reinforcement learning "
      "for simulated robot soccer"};
  app.set_version_flag("--version", std::string("gnp ") + gnp::version_string());
  app.require_subcommand(1);

  std::map<CLI::App*, gnp::cli::action> actions;
  for (const auto& c : gnp::cli::commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    actions.emplace(sub, c.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One clear line and status 2, like every other bad input.
    // The message may echo a flag's value, of any size and any bytes: cut like input_error's.
    std::cerr << "gnp: error: " << gnp::excerpt(e.what(), gnp::input_error::max_detail)
              << "\nRun with --help for more information.\n";
    return gnp::cli::exit_bad_input;
  }

  try {
    for (const auto& [sub, act] : actions)
      if (sub->parsed()) return act();
  } catch (const gnp::input_error& e) {
    std::cerr << "gnp: error: " << e.what() << "\n";
    return gnp::cli::exit_bad_input;
  } catch (const std::exception& e) {
    // A failure's message may carry input too (a file name, a value a library quotes).
    std::cerr << "gnp: failed: " << gnp::excerpt(e.what(), 2 * gnp::input_error::max_detail)
              << "\n";
    return gnp::cli::exit_failure;
  }
  return gnp::cli::exit_failure;
}

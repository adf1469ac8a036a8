#pragma once
// Subcommands of `gnp`. Each lives in its own file under cli/commands/ and registers itself:
//
//   [[maybe_unused]] const bool registered = [] {
//     gnp::cli::add_command({"sim", "Run the simulator with a controller", 30,
//                            [](CLI::App& app) -> gnp::cli::action {
//                              auto opts = std::make_shared<options>();
//                              app.add_option("--steps", opts->steps, "...");
//                              return [opts] { return run(*opts); };
//                            }});
//     return true;
//   }();
//
// `setup` declares the options on the subcommand and returns the action to run when the
// subcommand is chosen; the action returns the process exit status. An `input_error` thrown by
// an action is printed as one line and exits with status 2.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace gnp::cli {

using action = std::function<int()>;

struct command {
  std::string name;
  std::string description;
  int order = 100;  ///< position in `gnp --help`
  std::function<action(CLI::App&)> setup;
};

void add_command(command c);
const std::vector<command>& commands();

/// Exit statuses shared by all commands.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_bad_input = 2;

}  // namespace gnp::cli

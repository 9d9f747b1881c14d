#pragma once
// Each command lives in its own file and registers itself here, so adding a command is one
// file: define `void addFooCommand(CLI::App& app)` that creates the subcommand and sets its
// callback (which stores its exit code with setExitCode), then
// `MUSCO_REGISTER_COMMAND(order, addFooCommand);` where `order` sorts the --help listing.
#include <CLI/CLI.hpp>

#include <utility>
#include <vector>

namespace musco::cli {

using CommandFactory = void (*)(CLI::App&);

std::vector<std::pair<int, CommandFactory>>& commandFactories();

struct CommandRegistration {
  CommandRegistration(int order, CommandFactory factory) {
    commandFactories().emplace_back(order, factory);
  }
};

/// Exit codes, documented in `musco --help`.
enum ExitCode : int {
  kSuccess = 0,
  kFailed = 1,     ///< the computation ran but did not succeed (solver or verification)
  kBadInput = 2,   ///< bad command line or bad input file: nothing was written
  kInternal = 3,   ///< a bug in musco
};

void setExitCode(int code);
int exitCode();

}  // namespace musco::cli

#define MUSCO_REGISTER_COMMAND(order, factory) \
  static ::musco::cli::CommandRegistration musco_register_##factory(order, factory)

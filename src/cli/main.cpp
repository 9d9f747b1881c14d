// musco: the command-line tool. Thin: parse options, call the library, print the summary.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/setup_file.hpp"
#include "common/error.hpp"

namespace musco::cli {

std::vector<std::pair<int, CommandFactory>>& commandFactories() {
  static std::vector<std::pair<int, CommandFactory>> factories;
  return factories;
}

namespace {
int currentExitCode = kSuccess;
}
void setExitCode(int code) { currentExitCode = code; }
int exitCode() { return currentExitCode; }

}  // namespace musco::cli

int main(int argc, char** argv) {
  using namespace musco::cli;
  CLI::App app{"musco: muscle redundancy by direct collocation (OpenSim models and data)", "musco"};
  app.set_version_flag("--version", std::string("musco ") + MUSCO_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Run `musco <command> --help` for a command's options. A command may take a TOML setup\n"
      "file as its first argument; its keys are the long option names (musco solve's\n"
      "problem file has its own tables: docs/solve.md).\n"
      "Exit codes: 0 success; 1 the computation ran but failed (solver or verification);\n"
      "2 bad command line or input file (nothing written); 3 internal error (a bug).");

  auto& factories = commandFactories();
  std::stable_sort(factories.begin(), factories.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [order, factory] : factories) factory(app);

  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    // `musco solve PROBLEM.toml`: a problem file of its own structure (docs/solve.md), read by
    // the command, not a setup file of option names.
    if (args.size() >= 2 && args[0] != "solve") {
      std::vector<std::string> rest(args.begin() + 1, args.end());
      rest = expandSetupFile(rest);
      args.resize(1);
      args.insert(args.end(), rest.begin(), rest.end());
    }
    std::reverse(args.begin(), args.end());  // CLI11 takes a reversed argument vector
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kSuccess : kBadInput;
  } catch (const musco::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const musco::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kFailed;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kInternal;
  }
  return exitCode();
}

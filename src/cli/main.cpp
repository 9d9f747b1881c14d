// musco: the command-line tool. Thin: parse options, call the library, print the summary.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

#include "cli/argument_checks.hpp"
#include "cli/command_registry.hpp"
#include "cli/did_you_mean.hpp"
#include "cli/setup_file.hpp"
#include "cli/setup_writer.hpp"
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

namespace {

CLI::App* findCommand(CLI::App& app, const std::string& name) {
  for (CLI::App* c : app.get_subcommands({}))
    if (c->get_name() == name) return c;
  return nullptr;
}

/// "musco inverse: unknown option '--mesh-intervl' (did you mean '--mesh-interval'?)" for the
/// first `--option` the command does not have; empty when every option is known.
std::string unknownOptionMessage(CLI::App& app, const std::vector<std::string>& args) {
  CLI::App* command = args.empty() ? nullptr : findCommand(app, args[0]);
  if (command == nullptr) return "";
  std::vector<std::string> names;
  for (const CLI::Option* o : command->get_options())
    for (const std::string& n : o->get_lnames()) names.push_back(n);
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") break;  // the rest is positional (batch --slurm's sbatch options)
    if (a.size() < 3 || a.rfind("--", 0) != 0) continue;
    const std::string name = a.substr(2, a.find('=') - 2);
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    const std::optional<std::string> near = closestName(name, names);
    return "musco " + args[0] + ": unknown option '--" + name + "'" +
           (near ? " (did you mean '--" + *near + "'?)" : " (see `musco " + args[0] + " --help`)");
  }
  return "";
}

/// A setup file's array reaches its option as one comma-separated value (setup_file.cpp), so
/// every named option that takes several values must split on commas: `weld = ["a", "b"]` was
/// once read as one joint named "a,b". Checked at every start, so a list option added without
/// ->delimiter(',') fails every test that runs musco. Empty when all do.
std::string listOptionWithoutCommas(CLI::App& app) {
  for (CLI::App* command : app.get_subcommands({}))
    for (const CLI::Option* o : command->get_options())
      if (!o->get_lnames().empty() && o->get_items_expected_max() > 1 && o->get_delimiter() != ',')
        return "option --" + o->get_lnames().front() + " of musco " + command->get_name() +
               " takes several values but does not split them on commas (a setup file's "
               "array could not give them)";
  return "";
}

}  // namespace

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
  addWriteSetupOptions(app);
  if (const std::string unsplit = listOptionWithoutCommas(app); !unsplit.empty()) {
    std::fprintf(stderr, "musco: internal error: %s\n", unsplit.c_str());
    return kInternal;
  }

  std::string setupFile;
  std::vector<std::string> fromSetupFile;  // the `--key=value` arguments the file gave
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    // `musco solve PROBLEM.toml`, `musco batch MANIFEST.toml` and `musco calibrate
    // MANIFEST.toml`: files of their own structure (docs/solve.md, docs/batch.md,
    // docs/calibrate.md), read by the command, not setup files of option names.
    if (args.size() >= 2 && args[0] != "solve" && args[0] != "batch" && args[0] != "calibrate") {
      const std::vector<std::string> given(args.begin() + 1, args.end());
      CLI::App* command = findCommand(app, args[0]);
      const SetupKeys keys{args[0], command ? setupKeysOf(*command) : std::vector<std::string>{}};
      const std::vector<std::string> rest = expandSetupFile(given, command ? &keys : nullptr);
      if (rest != given) {  // the file's arguments come first, the explicit ones after
        setupFile = given[0];
        fromSetupFile.assign(rest.begin(),
                             rest.end() - static_cast<std::ptrdiff_t>(given.size() - 1));
      }
      args.resize(1);
      args.insert(args.end(), rest.begin(), rest.end());
    }
    rejectNaNValues(args);
    // Before CLI11 checks the required options, so a typo is named first.
    const std::string unknown = unknownOptionMessage(app, args);
    if (!unknown.empty()) throw musco::InputError(unknown);
    std::reverse(args.begin(), args.end());  // CLI11 takes a reversed argument vector
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    // CLI11 names the argument, not where it came from: name the setup file's key.
    for (const std::string& a : fromSetupFile)
      if (e.get_exit_code() != 0 && std::string(e.what()).find(a) != std::string::npos) {
        std::cerr << "error: " << setupFile << ": key '" << a.substr(2, a.find('=') - 2)
                  << "': " << e.what() << "\n";
        return kBadInput;
      }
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

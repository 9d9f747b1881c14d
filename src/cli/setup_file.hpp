#pragma once
// `musco <command> SETUP.toml [--option value ...]`: the setup file's keys are the long option
// names without dashes (`mesh-interval = 0.02`; `mesh_interval` is accepted too). Options given
// on the command line win over the file. Relative paths in the file are relative to the file.
#include <string>
#include <vector>

namespace musco::cli {

/// Expands a TOML setup file, if args[0] (the first argument after the command) names one,
/// into `--key=value` arguments placed before the explicit ones. Throws InputError on a
/// malformed file.
std::vector<std::string> expandSetupFile(const std::vector<std::string>& args);

}  // namespace musco::cli

#pragma once
// `musco <command> SETUP.toml [--option value ...]`: the setup file's keys are the long option
// names without dashes (`mesh-interval = 0.02`; `mesh_interval` is accepted too). Options given
// on the command line win over the file. Relative paths in the file are relative to the file.
// `musco <command> --write-setup F.toml` writes such a file (setup_writer.hpp).
#include <toml++/toml.h>

#include <set>
#include <string>
#include <vector>

namespace musco::cli {

/// The keys a command's setup file may hold: its long option names without the dashes.
struct SetupKeys {
  std::string command;             ///< names it in messages (`musco <command>`)
  std::vector<std::string> names;  ///< `mesh-interval`, …
};

/// Expands a TOML setup file, if args[0] (the first argument after the command) names one,
/// into `--key=value` arguments placed before the explicit ones. Throws InputError on a
/// malformed file and, when `keys` is given, on a key that is not one of them, naming the file,
/// the line and the key with the closest known key (did_you_mean.hpp).
std::vector<std::string> expandSetupFile(const std::vector<std::string>& args,
                                         const SetupKeys* keys = nullptr);

/// The `--key=value` arguments of a table of option keys, in the file's order: arrays joined
/// by commas, mappings as NAME=VALUE[+VALUE…] entries, `false` flags dropped, relative paths of
/// path keys made relative to `file`'s folder; keys in `skipKeys` left out. With `keys`, an
/// unknown key is an InputError naming the file and line.
std::vector<std::string> tableArguments(const toml::table& table, const std::string& file,
                                        const SetupKeys* keys,
                                        const std::set<std::string>& skipKeys = {});

/// Keys whose values are file or folder paths: relative to the setup file's folder.
bool isPathKey(const std::string& key);

}  // namespace musco::cli

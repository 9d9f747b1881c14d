#pragma once
// `musco <command> --write-setup F.toml`: a setup file (setup_file.hpp) with every option of the
// command, each under a one-line comment (its help text), set to the value the command line gave
// or else to its default; an option with neither is written commented out (`# t0 =`), so that
// the file reads back as the same run. Paths are written relative to the setup file's folder,
// as the file is read. Nothing else runs: required options may be missing, and the file is
// written whole or not at all.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace musco::cli {

/// Adds `--write-setup FILE` to every subcommand of `app` but `batch` (a manifest); `solve`'s
/// writes a problem file template (solve/problem_template.hpp), its setup being a problem file
/// (docs/solve.md).
void addWriteSetupOptions(CLI::App& app);

/// The text of the setup file at `path` for `command`'s options as parsed.
std::string formatSetupFile(CLI::App& command, const std::string& path);

/// The keys a setup file of `command` may hold (its long option names, without dashes).
std::vector<std::string> setupKeysOf(CLI::App& command);

}  // namespace musco::cli

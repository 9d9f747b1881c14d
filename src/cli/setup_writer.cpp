#include "cli/setup_writer.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <regex>

#include "cli/setup_file.hpp"
#include "io/atomic_file.hpp"
#include "solve/problem_template.hpp"

namespace musco::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kWriteSetup = "--write-setup";

/// The key of an option in a setup file: its first long name, else its positional name.
std::string keyOf(const CLI::Option* o) {
  return o->get_lnames().empty() ? o->get_name(true, false) : o->get_lnames().front();
}

bool writtenToSetup(const CLI::Option* o) {
  const std::string key = keyOf(o);
  return !key.empty() && key != "help" && key != "write-setup" && !o->get_lnames().empty();
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

/// A TOML number if the text is one, else a TOML string.
std::string scalar(const std::string& text) {
  static const std::regex number(R"([+-]?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?)");
  return std::regex_match(text, number) ? text : quoted(text);
}

std::string pathValue(const std::string& value, const fs::path& setupFolder) {
  if (value.empty()) return value;
  const fs::path absolute = fs::absolute(value).lexically_normal();
  const fs::path relative = absolute.lexically_relative(setupFolder);
  // Relative only when the two share more than the root: `../models/x.osim`, not `../../usr/…`.
  int up = 0, depth = 0;
  for (const fs::path& part : relative)
    if (part == "..") ++up;
  for (const fs::path& part : setupFolder.relative_path()) depth += part.empty() ? 0 : 1;
  return relative.empty() || up >= depth ? absolute.string() : relative.string();
}

/// The option's value as a TOML value (empty: none).
std::string tomlValue(CLI::Option* o, const fs::path& setupFolder) {
  const bool flag = o->get_expected_max() == 0;  // add_flag sets expected(0)
  if (flag) return o->count() > 0 && o->as<bool>() ? "true" : "false";
  std::vector<std::string> items;
  if (o->count() > 0) {
    items = o->results();
  } else {
    if (o->get_default_str().empty()) o->capture_default_str();
    const std::string d = o->get_default_str();
    if (d.empty() || d == "[]") return "";
    items = {d};
  }
  const bool path = isPathKey(keyOf(o));
  const bool list = o->get_items_expected_max() > 1;
  std::string out;
  for (const std::string& item : items) {
    if (!out.empty()) out += ", ";
    out += path ? quoted(pathValue(item, setupFolder)) : scalar(item);
  }
  return list ? "[" + out + "]" : out;
}

}  // namespace

std::vector<std::string> setupKeysOf(CLI::App& command) {
  std::vector<std::string> keys;
  for (const CLI::Option* o : command.get_options())
    if (writtenToSetup(o)) keys.push_back(keyOf(o));
  return keys;
}

std::string formatSetupFile(CLI::App& command, const std::string& path) {
  const fs::path folder = fs::absolute(path).parent_path().lexically_normal();
  std::string text = fmt::format(
      "# musco {} setup file, written by `musco {} --write-setup` (musco {}).\n"
      "# Run: musco {} {} [--option value …] (options given on the command line win).\n"
      "# Every option with its default; an option without one is commented out. Paths are "
      "relative to this file.\n",
      command.get_name(), command.get_name(), MUSCO_VERSION, command.get_name(),
      fs::path(path).filename().string());
  for (CLI::Option* o : command.get_options()) {
    if (!writtenToSetup(o)) continue;
    std::string help = o->get_description();
    for (char& c : help)
      if (c == '\n') c = ' ';
    if (o->get_required()) help += " (required)";
    const std::string value = tomlValue(o, folder);
    text += "\n# " + help + "\n";
    text += (value.empty() ? "# " + keyOf(o) + " =" : keyOf(o) + " = " + value) + "\n";
  }
  return text;
}

void addWriteSetupOptions(CLI::App& app) {
  for (CLI::App* command : app.get_subcommands({})) {
    if (command->get_name() == "solve") {
      // Its setup is a problem file of tables (docs/solve.md), not option names.
      command
          ->add_option_function<std::string>(
              kWriteSetup,
              [](const std::string& path) {
                writeFileAtomically(path, problemFileTemplate("model.osim"));
                fmt::print("setup:     {}\n", path);
                throw CLI::Success();
              },
              "Write a problem file with every table and key, each with its default and a "
              "comment ([model] file to fill in), and do nothing else")
          ->type_name("FILE");
      continue;
    }
    if (command->get_name() == "batch" || command->get_name() == "calibrate")
      continue;  // a manifest, not options
    // CLI11 runs option callbacks in the order the options were added, and all of them before
    // it checks the required options: this one, added last, sees every value parsed and ends
    // the run (CLI::Success: exit 0) before the command's own callback or any requirement.
    command
        ->add_option_function<std::string>(
            kWriteSetup,
            [command](const std::string& path) {
              writeFileAtomically(path, formatSetupFile(*command, path));
              fmt::print("setup:     {}\n", path);
              throw CLI::Success();
            },
            "Write every option of this command, with its value or default, to this TOML "
            "setup file, and do nothing else")
        ->type_name("FILE");
  }
}

}  // namespace musco::cli

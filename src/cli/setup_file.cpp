#include "cli/setup_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>

#include "cli/did_you_mean.hpp"
#include "common/error.hpp"
#include "solve/toml_table.hpp"

namespace musco::cli {
namespace {

namespace fs = std::filesystem;

// Keys whose values are file or folder paths: resolved against the setup file's folder.
const std::set<std::string> kPathKeys = {"model",
                                         "function-based-paths",
                                         "kinematics",
                                         "external-loads",
                                         "output",
                                         "outputs",
                                         "actuators",
                                         "solution",
                                         "plots",
                                         "emg",
                                         "initial-guess-file",
                                         "verify",
                                         "reference",
                                         "report",
                                         "file",
                                         "output-prefix",
                                         "problem",
                                         "moment-arms",
                                         "states-reference"};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string scalarText(const toml::node& node, const std::string& file, const std::string& key) {
  if (auto s = node.value<std::string>()) return *s;
  if (node.is_integer()) return std::to_string(*node.value<int64_t>());
  if (auto d = node.value<double>()) return fmt::format("{}", *d);  // shortest that reads back
  if (auto b = node.value<bool>()) return *b ? "true" : "false";
  throw InputError(file, "key '" + key + "'", "expected a string, number or boolean");
}

void checkKey(const std::string& file, const toml::key& rawKey, const std::string& key,
              const SetupKeys& keys) {
  for (const std::string& name : keys.names)
    if (name == key) return;
  const std::optional<std::string> near = closestName(key, keys.names);
  throw InputError(
      file, static_cast<int>(rawKey.source().begin.line),
      "unknown key '" + std::string(rawKey.str()) + "' for musco " + keys.command +
          (near ? " (did you mean '" + *near + "'?)"
                : " (`musco " + keys.command + " --write-setup FILE.toml` writes every key)"));
}

}  // namespace

bool isPathKey(const std::string& key) { return kPathKeys.count(key) > 0; }

std::vector<std::string> tableArguments(const toml::table& table, const std::string& file,
                                        const SetupKeys* keys,
                                        const std::set<std::string>& skipKeys) {
  const fs::path base = fs::path(file).parent_path();
  std::vector<std::string> expanded;
  for (const auto& [rawKey, node] : table) {
    std::string key(rawKey.str());
    std::replace(key.begin(), key.end(), '_', '-');
    if (keys != nullptr) checkKey(file, rawKey, key, *keys);
    if (skipKeys.count(key)) continue;
    std::string value;
    if (const toml::table* map = node.as_table()) {
      // A mapping (`[emg-map]`: `gastrocnemius = ["gasmed_r", "gaslat_r"]`): the option's
      // NAME=VALUE[+VALUE…] entries, comma separated.
      for (const auto& [name, entry] : *map) {
        if (!value.empty()) value += ",";
        value += std::string(name.str()) + "=";
        if (const toml::array* values = entry.as_array()) {
          for (size_t i = 0; i < values->size(); ++i)
            value += (i ? "+" : "") + scalarText(*values->get(i), file, key);
        } else {
          value += scalarText(entry, file, key);
        }
      }
    } else if (const toml::array* array = node.as_array()) {
      for (const toml::node& element : *array) {
        if (!value.empty()) value += ",";
        value += scalarText(element, file, key);
      }
    } else if (node.is_boolean() && !*node.value<bool>()) {
      // Every flag defaults to off: `forward = false` is the flag not given (passing
      // `--forward=false` would still count as given for CLI11's `needs`).
      continue;
    } else {
      value = scalarText(node, file, key);
      if (kPathKeys.count(key) && !value.empty() && fs::path(value).is_relative())
        value = (base / value).lexically_normal().string();
    }
    expanded.push_back("--" + key + "=" + value);
  }
  return expanded;
}

std::vector<std::string> expandSetupFile(const std::vector<std::string>& args,
                                         const SetupKeys* keys) {
  if (args.empty() || !endsWith(args[0], ".toml")) return args;
  const std::string file = args[0];
  const toml::table table = parseTomlFile(file, "setup file");
  std::set<std::string> explicitKeys;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) == 0) explicitKeys.insert(a.substr(2, a.find('=') - 2));
  }
  std::vector<std::string> expanded = tableArguments(table, file, keys, explicitKeys);
  expanded.insert(expanded.end(), args.begin() + 1, args.end());
  return expanded;
}

}  // namespace musco::cli

#include "cli/setup_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <set>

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
                                         "states-reference"};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string scalarText(const toml::node& node, const std::string& file, const std::string& key) {
  if (auto s = node.value<std::string>()) return *s;
  if (node.is_integer()) return std::to_string(*node.value<int64_t>());
  if (auto d = node.value<double>()) {
    std::ostringstream out;
    out.precision(17);
    out << *d;
    return out.str();
  }
  if (auto b = node.value<bool>()) return *b ? "true" : "false";
  throw InputError(file, "key '" + key + "'", "expected a string, number or boolean");
}

}  // namespace

std::vector<std::string> expandSetupFile(const std::vector<std::string>& args) {
  if (args.empty() || !endsWith(args[0], ".toml")) return args;
  const std::string file = args[0];
  const toml::table table = parseTomlFile(file, "setup file");
  const fs::path base = fs::path(file).parent_path();

  std::set<std::string> explicitKeys;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) == 0) explicitKeys.insert(a.substr(2, a.find('=') - 2));
  }

  std::vector<std::string> expanded;
  for (const auto& [rawKey, node] : table) {
    std::string key(rawKey.str());
    std::replace(key.begin(), key.end(), '_', '-');
    if (explicitKeys.count(key)) continue;
    std::string value;
    if (const toml::array* array = node.as_array()) {
      for (const toml::node& element : *array) {
        if (!value.empty()) value += ",";
        value += scalarText(element, file, key);
      }
    } else {
      value = scalarText(node, file, key);
      if (kPathKeys.count(key) && !value.empty() && fs::path(value).is_relative())
        value = (base / value).lexically_normal().string();
    }
    expanded.push_back("--" + key + "=" + value);
  }
  expanded.insert(expanded.end(), args.begin() + 1, args.end());
  return expanded;
}

}  // namespace musco::cli

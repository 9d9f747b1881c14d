#include "batch/job.hpp"

#include <filesystem>
#include <map>

namespace musco::batch {

std::vector<std::string> commandLine(const Job& job, const std::string& folder) {
  std::vector<std::string> args{job.command};
  args.insert(args.end(), job.inputs.begin(), job.inputs.end());
  for (const JobArgument& a : job.arguments) {
    const std::string value = a.kind == ArgumentKind::Output
                                  ? (std::filesystem::path(folder) / a.value).string()
                                  : a.value;
    args.push_back("--" + a.key + "=" + value);
  }
  return args;
}

std::string outputPath(const Job& job, const std::string& key, const std::string& folder) {
  for (const JobArgument& a : job.arguments)
    if (a.kind == ArgumentKind::Output && a.key == key)
      return (std::filesystem::path(folder) / a.value).string();
  return "";
}

const std::vector<OutputOption>& outputOptionsOf(const std::string& command) {
  static const std::map<std::string, std::vector<OutputOption>> table = {
      {"inverse",
       {{"output", "solution.sto", true},
        {"outputs", "outputs.sto", true},
        {"verify", "verify.json", false},
        {"report", "report.html", false},
        {"plots", "plots", false}}},
      {"track",
       {{"output", "solution.sto", true},
        {"outputs", "outputs.sto", false},
        {"verify", "verify.json", false},
        {"plots", "plots", false}}},
      {"solve", {{"output", "solution.sto", true}}},
      {"verify", {{"output", "verify.json", true}, {"plots", "plots", false}}},
      {"report", {{"output", "report.html", true}, {"png", "png", false}}},
      {"id", {{"output", "id.sto", true}}},
      {"static-optimization", {{"output-prefix", "so", true}}},
      {"geometry", {{"output", "lengths.sto", true}, {"moment-arms", "moment_arms.sto", false}}},
      {"fit-paths", {{"output", "paths.xml", true}}},
      {"compare", {{"report", "compare.json", true}}},
  };
  static const std::vector<OutputOption> none;
  const auto it = table.find(command);
  return it == table.end() ? none : it->second;
}

}  // namespace musco::batch

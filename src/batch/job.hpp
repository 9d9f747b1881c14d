#pragma once
// One job of a batch, ready to run: a musco command and its arguments, each marked as a plain
// value, an input path (hashed by content, job_hash.hpp) or an output (a name inside the job's
// folder, which the batch chooses: the job writes into a temporary folder that is renamed into
// place when the job has succeeded, so a killed batch never leaves half a result).
#include <string>
#include <vector>

namespace musco::batch {

enum class ArgumentKind { Value, InputPath, Output };

struct JobArgument {
  std::string key;  ///< the long option without dashes
  /// Output: a file or folder name inside the job's folder; InputPath: a path, or "@job/file"
  /// (another job's output, resolved by the scheduler once that job has finished).
  std::string value;
  ArgumentKind kind = ArgumentKind::Value;
};

struct Job {
  std::string name, command;
  std::vector<std::string> inputs;  ///< positional input files (solve's problem file)
  std::vector<JobArgument> arguments;
  std::vector<int> dependencies;  ///< indices of jobs that must have succeeded first
  bool runAfterFailure = false;   ///< run once they have finished, even if one failed
};

/// The arguments after the executable: `command [inputs…] --key=value…`, outputs inside `folder`
/// (empty: the bare names, for a job run in its folder).
std::vector<std::string> commandLine(const Job& job, const std::string& folder);

/// The value of the output option `key` inside `folder` ("" when the job has no such output).
std::string outputPath(const Job& job, const std::string& key, const std::string& folder);

/// The options of `command` that name its outputs, with the name a batch gives each; `always`
/// ones are given even when the manifest does not ask (inverse's `outputs`: the summary's worst
/// residual and largest reserve are read from it).
struct OutputOption {
  const char* key;
  const char* defaultName;
  bool always;
};
const std::vector<OutputOption>& outputOptionsOf(const std::string& command);

}  // namespace musco::batch

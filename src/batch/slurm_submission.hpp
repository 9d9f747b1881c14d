#pragma once
// `musco batch MANIFEST --slurm [-- sbatch options]`: the manifest as a Slurm job array, one
// array task per shard (shards.hpp). Slurm does the distribution: each task runs
// `musco batch MANIFEST --shard $SLURM_ARRAY_TASK_ID/N --jobs ${SLURM_CPUS_PER_TASK:-1}` and
// writes its shard summary; `musco batch MANIFEST --collect` merges them once the array is done.
// The script goes to <results>/slurm/musco-batch.sbatch (tools/slurm/ has the same by hand),
// the tasks' logs to <results>/slurm/<array job id>_<task>.log.
#include <string>
#include <vector>

namespace musco::batch {

struct SlurmSubmission {
  std::string executable;     ///< the musco executable the tasks run (absolute)
  std::string manifest;       ///< absolute
  std::string results;        ///< absolute
  bool resultsGiven = false;  ///< --results was given: the tasks get it too
  int shards = 1;
  std::vector<std::string> sbatchOptions;  ///< given to sbatch after musco's own (so they win)
  std::string sbatch = "sbatch";
};

/// The job script's text.
std::string formatSbatchScript(const SlurmSubmission& s, const std::string& version);

/// The sbatch command line (without the program name).
std::vector<std::string> sbatchArguments(const SlurmSubmission& s, const std::string& script);

/// Writes the script, removes the shard summaries of an earlier sharding and runs sbatch;
/// returns sbatch's output (the array job's id, --parsable). Throws Error naming sbatch's
/// message when it fails or cannot be run.
std::string submitToSlurm(const SlurmSubmission& s, const std::string& version);

}  // namespace musco::batch

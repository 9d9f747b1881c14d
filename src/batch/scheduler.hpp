#pragma once
// Runs a batch's jobs on this machine, at most `concurrency` at once, each as a child process
// (child_process.hpp), in the manifest's order as their dependencies allow.
//
// Folders, inside the results folder:
//   <job>/           a job's result: its outputs, stdout.txt, stderr.txt and batch-job.json
//                    (the stamp: the inputs' hash and the summary's figures)
//   <job>.failed/    the last failed attempt's files, for a look at what went wrong
//   .tmp/<job>.<pid>/  a job while it runs; renamed to <job>/ (atomically exchanged with the
//                    previous result) only once it has succeeded
// A job is skipped as `up-to-date` when <job>/batch-job.json names the hash of its inputs now
// and every output it lists is there. A failed job's dependents are `blocked`; every other job
// still runs. SIGINT or SIGTERM stops the running jobs (their temporary folders are removed)
// and returns what finished, the rest `interrupted`.
#include <string>
#include <vector>

#include "batch/job.hpp"
#include "batch/job_record.hpp"

namespace musco::batch {

struct BatchRun {
  std::string results;     ///< the results folder (created if missing)
  std::string executable;  ///< the musco executable that runs each job
  std::string version;     ///< musco's version, part of every job's hash
  int concurrency = 1;
  bool progress = true;  ///< the progress line on stderr
};

/// Runs the `selected` jobs (indices into `jobs`, each one's dependencies selected too) and
/// returns their records in the order of `selected`.
std::vector<JobRecord> runJobs(const std::vector<Job>& jobs, const std::vector<int>& selected,
                               const BatchRun& run);

/// "1m05s", "42s", "2h03m": an ETA or a wall time for the progress line.
std::string formatDuration(double seconds);

}  // namespace musco::batch

#pragma once
// What a batch knows about a job once it has run (or been skipped): one row of summary.csv,
// and, for a job that succeeded, the stamp `batch-job.json` kept in its folder that lets a
// rerun skip it while its inputs hash the same and its outputs are all there.
#include <optional>
#include <string>
#include <vector>

namespace musco::batch {

/// `done` ran and succeeded; `up-to-date` skipped, its folder already holds the result of the
/// same inputs; `failed` ran and exited non-zero (or was killed); `blocked` not run, a job it
/// depends on failed or was blocked; `interrupted` stopped by a signal to the batch; `missing`
/// (--collect only) no shard summary lists it.
struct JobRecord {
  std::string name, command, status;
  int exitCode = -1;
  double wallSeconds = 0;
  long peakRssKb = 0;  ///< the child's peak resident set (getrusage's ru_maxrss)
  std::optional<double> objective;
  std::optional<long> iterations;
  std::optional<double> worstResidual;   ///< max |force-balance residual| (N·m or N)
  std::optional<double> largestReserve;  ///< max |non-muscle actuator force| (N·m or N)
  std::string verify;                    ///< "pass", "fail" or "" (no verification)
  std::vector<std::string> outputs;      ///< paths of the files the job wrote
  std::string message;                   ///< why it failed or was blocked
  std::string hash;                      ///< of its inputs (job_hash.hpp)
};

bool succeeded(const JobRecord& r);  ///< done or up-to-date

/// The stamp's JSON text and back (nullopt for a missing or unreadable stamp: not up to date).
std::string toStampJson(const JobRecord& r);
std::optional<JobRecord> readStamp(const std::string& path);

/// summary.csv: a header line, then one row per record (RFC 4180 quoting; outputs joined by ';').
std::string formatSummaryCsv(const std::vector<JobRecord>& records);
/// Throws InputError naming the file and line for a malformed summary.
std::vector<JobRecord> readSummaryCsv(const std::string& path);

}  // namespace musco::batch

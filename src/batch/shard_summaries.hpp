#pragma once
// Where a batch writes its summary: <results>/summary.csv for a whole run, and
// <results>/summary-shard-I-of-N.csv for shard I of N; `musco batch --collect` merges the
// shards' files into summary.csv, in manifest order.
#include <string>
#include <vector>

#include "batch/job.hpp"
#include "batch/job_record.hpp"

namespace musco::batch {

/// summary.csv (count 0) or summary-shard-<index>-of-<count>.csv, in `results`.
std::string summaryPath(const std::string& results, int index = 0, int count = 0);

/// The shard summary files in `results`, as (index, count, path), sorted.
struct ShardSummaryFile {
  int index = 0, count = 0;
  std::string path;
};
std::vector<ShardSummaryFile> findShardSummaries(const std::string& results);

/// One record per job, in `jobs`' order, from the shard summaries of one sharding: a job no
/// summary lists is `missing`, and `absentShards` names the shards without a file. Throws
/// InputError when there is no shard summary, or files of two different shard counts.
std::vector<JobRecord> collectShardSummaries(const std::string& results,
                                             const std::vector<Job>& jobs,
                                             std::vector<int>& absentShards);

}  // namespace musco::batch

#include "batch/shard_summaries.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>

#include "common/error.hpp"

namespace musco::batch {

namespace fs = std::filesystem;

std::string summaryPath(const std::string& results, int index, int count) {
  const std::string name =
      count == 0 ? "summary.csv" : fmt::format("summary-shard-{}-of-{}.csv", index, count);
  return (fs::path(results) / name).string();
}

std::vector<ShardSummaryFile> findShardSummaries(const std::string& results) {
  static const std::regex pattern("summary-shard-([0-9]+)-of-([0-9]+)\\.csv");
  std::vector<ShardSummaryFile> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(results, ec)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, m, pattern))
      files.push_back({std::stoi(m[1]), std::stoi(m[2]), e.path().string()});
  }
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a.count, a.index) < std::make_pair(b.count, b.index);
  });
  return files;
}

std::vector<JobRecord> collectShardSummaries(const std::string& results,
                                             const std::vector<Job>& jobs,
                                             std::vector<int>& absentShards) {
  const std::vector<ShardSummaryFile> files = findShardSummaries(results);
  if (files.empty())
    throw InputError(results, 0,
                     "no shard summaries (summary-shard-I-of-N.csv) to collect: run the shards "
                     "first (musco batch MANIFEST --shard I/N, or --slurm)");
  const int count = files.front().count;
  for (const ShardSummaryFile& f : files)
    if (f.count != count)
      throw InputError(results, 0,
                       fmt::format("shard summaries of {} and of {} shards: remove the files of "
                                   "the sharding that is not current",
                                   count, f.count));
  std::map<std::string, JobRecord> byName;
  std::vector<bool> present(count + 1, false);
  for (const ShardSummaryFile& f : files) {
    if (f.index < 1 || f.index > count) continue;
    present[f.index] = true;
    for (JobRecord& r : readSummaryCsv(f.path)) byName[r.name] = std::move(r);
  }
  absentShards.clear();
  for (int i = 1; i <= count; ++i)
    if (!present[i]) absentShards.push_back(i);
  std::vector<JobRecord> records;
  for (const Job& job : jobs) {
    const auto it = byName.find(job.name);
    if (it != byName.end()) {
      records.push_back(it->second);
      continue;
    }
    JobRecord r;
    r.name = job.name;
    r.command = job.command;
    r.status = "missing";
    r.message = "no shard summary lists this job";
    records.push_back(r);
  }
  return records;
}

}  // namespace musco::batch

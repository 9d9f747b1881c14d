#pragma once
// Shards of a batch, for running it on several machines (a Slurm job array, one task per
// shard): jobs joined by dependencies, in either direction, form a group that stays on one
// shard (a verify runs where its inverse ran), and the groups, in the order of their first job
// in the manifest, are dealt to the shards in turn: shard I of N (1 ≤ I ≤ N) takes groups
// I, I + N, I + 2N, … Every job is in exactly one shard; a shard may be empty.
#include <vector>

#include "batch/job.hpp"

namespace musco::batch {

/// The groups, each in manifest order, ordered by their first job.
std::vector<std::vector<int>> dependencyGroups(const std::vector<Job>& jobs);

/// The jobs of shard `index` (1-based) of `count`, in manifest order.
std::vector<int> shardJobs(const std::vector<Job>& jobs, int index, int count);

}  // namespace musco::batch

#include "batch/shards.hpp"

#include <algorithm>
#include <numeric>

namespace musco::batch {
namespace {

int findRoot(std::vector<int>& parent, int j) {
  while (parent[j] != j) j = parent[j] = parent[parent[j]];
  return j;
}

}  // namespace

std::vector<std::vector<int>> dependencyGroups(const std::vector<Job>& jobs) {
  const int n = static_cast<int>(jobs.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int j = 0; j < n; ++j)
    for (int d : jobs[j].dependencies) {
      const int a = findRoot(parent, j), b = findRoot(parent, d);
      parent[std::max(a, b)] = std::min(a, b);  // the root is the group's first job
    }
  std::vector<std::vector<int>> groups;
  std::vector<int> groupOfRoot(n, -1);
  for (int j = 0; j < n; ++j) {
    const int root = findRoot(parent, j);
    if (groupOfRoot[root] < 0) {
      groupOfRoot[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[groupOfRoot[root]].push_back(j);
  }
  return groups;
}

std::vector<int> shardJobs(const std::vector<Job>& jobs, int index, int count) {
  const std::vector<std::vector<int>> groups = dependencyGroups(jobs);
  std::vector<int> selected;
  for (size_t g = static_cast<size_t>(index - 1); g < groups.size(); g += count)
    selected.insert(selected.end(), groups[g].begin(), groups[g].end());
  std::sort(selected.begin(), selected.end());
  return selected;
}

}  // namespace musco::batch

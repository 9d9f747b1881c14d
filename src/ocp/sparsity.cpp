#include "ocp/sparsity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace musco {

int LowerTriangleBuilder::operator()(int row, int col) {
  const auto key = std::make_pair(std::max(row, col), std::min(row, col));
  auto [it, inserted] = index_.try_emplace(key, static_cast<int>(pattern_.size()));
  if (inserted) pattern_.push_back({key.first, key.second});
  return it->second;
}

SparsityPattern denseLowerTriangle(const std::vector<int>& cols) {
  std::vector<int> sorted = cols;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  SparsityPattern pattern;
  for (size_t a = 0; a < sorted.size(); ++a)
    for (size_t b = 0; b <= a; ++b) pattern.push_back({sorted[a], sorted[b]});
  return pattern;
}

std::string checkPattern(const SparsityPattern& pattern, int rows, int cols, bool lowerTriangle) {
  std::set<SparsityEntry> seen;
  for (const SparsityEntry& e : pattern) {
    if (e.row < 0 || e.row >= rows || e.col < 0 || e.col >= cols)
      return fmt::format("entry ({}, {}) outside {} x {}", e.row, e.col, rows, cols);
    if (lowerTriangle && e.col > e.row)
      return fmt::format("entry ({}, {}) above the diagonal", e.row, e.col);
    if (!seen.insert(e).second) return fmt::format("entry ({}, {}) repeated", e.row, e.col);
  }
  return {};
}

}  // namespace musco

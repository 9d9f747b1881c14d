#pragma once
// Sparsity patterns of the per-grid-point functions y = f(z), y ∈ R^m, z ∈ R^n:
//   Jacobian pattern: the (row, col) pairs of ∂y/∂z that may be nonzero, values stored in
//   pattern order;
//   Hessian pattern: the lower-triangle (row >= col) pairs of ∂²(Σ_k w_k y_k)/∂z², the
//   union over k of the second-derivative patterns.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace musco {

struct SparsityEntry {
  int row = 0;
  int col = 0;
  friend bool operator==(const SparsityEntry& a, const SparsityEntry& b) {
    return a.row == b.row && a.col == b.col;
  }
  friend bool operator<(const SparsityEntry& a, const SparsityEntry& b) {
    return a.row < b.row || (a.row == b.row && a.col < b.col);
  }
};

using SparsityPattern = std::vector<SparsityEntry>;

/// Builds a lower-triangle pattern entry by entry, for functions that merge the Hessians of
/// others: (row, col) in either order is the entry (max, min), numbered in order of first use.
class LowerTriangleBuilder {
 public:
  /// The entry's index in pattern().
  int operator()(int row, int col);
  const SparsityPattern& pattern() const { return pattern_; }

 private:
  SparsityPattern pattern_;
  std::map<std::pair<int, int>, int> index_;
};

/// Per-thread scratch of at least n doubles (grown once, never shrunk): the evaluation buffers of
/// functions that wrap others (their callers must not allocate in steady state).
inline double* growScratch(std::vector<double>& buffer, size_t n) {
  if (buffer.size() < n) buffer.resize(n);
  return buffer.data();
}

/// Lower-triangle Hessian pattern of all pairs among `cols` (the dense block they span).
SparsityPattern denseLowerTriangle(const std::vector<int>& cols);

/// Empty when valid; otherwise a description naming the first bad entry (out of range,
/// duplicate, or above the diagonal when `lowerTriangle`).
std::string checkPattern(const SparsityPattern& pattern, int rows, int cols, bool lowerTriangle);

}  // namespace musco

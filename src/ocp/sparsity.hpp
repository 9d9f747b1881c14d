#pragma once
// Sparsity patterns of the per-grid-point functions y = f(z), y ∈ R^m, z ∈ R^n:
//   Jacobian pattern: the (row, col) pairs of ∂y/∂z that may be nonzero, values stored in
//   pattern order;
//   Hessian pattern: the lower-triangle (row >= col) pairs of ∂²(Σ_k w_k y_k)/∂z², the
//   union over k of the second-derivative patterns.
#include <string>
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

/// Lower-triangle Hessian pattern of all pairs among `cols` (the dense block they span).
SparsityPattern denseLowerTriangle(const std::vector<int>& cols);

/// Empty when valid; otherwise a description naming the first bad entry (out of range,
/// duplicate, or above the diagonal when `lowerTriangle`).
std::string checkPattern(const SparsityPattern& pattern, int rows, int cols, bool lowerTriangle);

}  // namespace musco

#pragma once
// The derivative layout of one output row of an OcpFunction that depends on N columns of the
// grid-point vector (a column −1 is a constant, not an input), for functions whose rows each
// have a small dense gradient and Hessian (forward-mode duals): the row's Jacobian entries in
// the order of `cols`, its lower-triangle Hessian entries registered with the function's
// LowerTriangleBuilder (entries shared with other rows are merged and summed), and the scatter
// of a dense gradient g (N) and Hessian H (N × N) of the row into the function's buffers:
//   jacobian[begin + n(i)] = s g_i        (n(i): i's rank among the present columns)
//   hessian[entry(i, j)] += s H_ij        (j ≤ i, both present; the caller zeroes the buffer)
#include <Eigen/Core>
#include <array>

#include "ocp/sparsity.hpp"

namespace musco {

template <int N>
struct DenseRowBlock {
  std::array<int, N> cols{};
  int jacobianBegin = 0;
  std::array<std::array<int, N>, N> hessian{};  ///< Hessian entry of (i, j), −1 when absent

  /// Appends the row's Jacobian entries to `jacobian` and its Hessian entries to `builder`.
  void declare(int row, SparsityPattern& jacobian, LowerTriangleBuilder& builder) {
    jacobianBegin = static_cast<int>(jacobian.size());
    for (int i = 0; i < N; ++i)
      if (cols[i] >= 0) jacobian.push_back({row, cols[i]});
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        hessian[i][j] = cols[i] >= 0 && cols[j] >= 0 && j <= i ? builder(cols[i], cols[j]) : -1;
  }

  void scatterJacobian(const Eigen::Matrix<double, N, 1>& g, double scale, double* out) const {
    int n = jacobianBegin;
    for (int i = 0; i < N; ++i)
      if (cols[i] >= 0) out[n++] = scale * g[i];
  }

  void addHessian(const Eigen::Matrix<double, N, N>& h, double scale, double* out) const {
    for (int i = 0; i < N; ++i)
      for (int j = 0; j <= i; ++j)
        if (hessian[i][j] >= 0) out[hessian[i][j]] += scale * h(i, j);
  }
};

}  // namespace musco

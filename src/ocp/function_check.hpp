#pragma once
// Derivative and sparsity check of an OcpFunction at one point, by central differences
// (step h_j = δ·max(1, |z_j|)), for tests (architecture.md habit 6):
//   Jacobian:  J_rj ≈ (y_r(z + h_j e_j) − y_r(z − h_j e_j)) / (2 h_j)
//   Hessian:   H_jk ≈ (g_k(z + h_j e_j) − g_k(z − h_j e_j)) / (2 h_j),  g = J(z)ᵀ w
//              (finite differences of the function's own exact Jacobian)
// Errors are |analytic − fd| / max(1, |fd|). An "undeclared" entry is a finite-difference
// value above `zeroTolerance` outside the declared pattern. Allocates: not for hot paths.
#include <string>
#include <vector>

#include "ocp/ocp_function.hpp"

namespace musco {

struct FunctionCheck {
  bool finite = true;        // values, Jacobian and Hessian all finite
  double jacobianError = 0;  // worst relative error over declared entries
  double hessianError = 0;
  int undeclaredJacobian = 0;  // nonzeros outside the declared pattern
  int undeclaredHessian = 0;
  std::string jacobianWorst;  // the worst Jacobian entry, for messages
  std::string hessianWorst;
  std::string undeclared;        // the last undeclared entry found
  std::string describe() const;  // all three
};

FunctionCheck checkFunction(const OcpFunction& f, const PointContext& ctx,
                            const std::vector<double>& z, const std::vector<double>& weights,
                            double delta = 1e-6, double zeroTolerance = 1e-7);

}  // namespace musco

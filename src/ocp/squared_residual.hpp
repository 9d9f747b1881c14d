#pragma once
// The cost form of a goal that is naturally a residual r(z) ∈ R^m (Moco's goals that are an
// endpoint constraint r = 0 in one mode and a cost in the other: periodicity, average speed):
//   c(z)    = Σ_i w_i r_i(z)²                                                (scalar)
//   ∇c      = 2 Σ_i w_i r_i ∇r_i
//   ∇²(ω c) = 2ω Σ_i w_i ∇r_i ∇r_iᵀ + ∇²(Σ_i (2ω w_i r_i) r_i)
// The second term is the inner function's Hessian with weights 2ω w_i r_i. Patterns: the
// columns r depends on (Jacobian), and the inner Hessian's entries together with every pair of
// columns in one row of the inner Jacobian (Hessian). The inputs are those of r, so z is
// [z_0 | z_N] for an endpoint residual. The scratch buffers are per thread (thread_local) and
// grown once; the residual must not itself be a SquaredResidual (checked).
#include <memory>
#include <vector>

#include "ocp/ocp_function.hpp"

namespace musco {

class SquaredResidual : public OcpFunction {
 public:
  /// `weights`: w_i, one per output of `residual`, each ≥ 0 (throws musco::Error otherwise, and
  /// for a residual that is a SquaredResidual).
  SquaredResidual(std::shared_ptr<const OcpFunction> residual, std::vector<double> weights);

  bool dependsOnTime() const override { return residual_->dependsOnTime(); }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  struct OuterTerm {
    int destination, a, b;  // H[destination] += 2ω w_row J[a] J[b]
    int row;
  };
  std::shared_ptr<const OcpFunction> residual_;
  std::vector<double> weights_;
  std::vector<int> jacobianDestination_;  // per inner Jacobian entry: its column's entry
  std::vector<int> hessianDestination_;   // per inner Hessian entry
  std::vector<OuterTerm> outer_;
};

}  // namespace musco

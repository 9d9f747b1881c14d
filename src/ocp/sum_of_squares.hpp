#pragma once
// A weighted sum of squares of selected variables of one grid point (the effort integrand of
// MocoControlGoal with exponent 2, also used for 0.01·Σζ²):
//   L(z) = Σ_j w_j (z_{c_j} − r_j)²,   ∂L/∂z_{c_j} = 2 w_j (z_{c_j} − r_j),
//   ∂²L/∂z_{c_j}² = 2 w_j   (scalar output; Hessian diagonal).
#include <vector>

#include "ocp/ocp_function.hpp"

namespace musco {

struct SquaredTerm {
  int col = 0;
  double weight = 1.0;
  double reference = 0.0;
};

class SumOfSquares : public OcpFunction {
 public:
  bool dependsOnTime() const override { return false; }
  /// Throws musco::Error if a column repeats or is outside [0, numInputs).
  SumOfSquares(std::string name, int numInputs, std::vector<SquaredTerm> terms);

  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  std::vector<SquaredTerm> terms_;
};

}  // namespace musco

#pragma once
// An affine function of one grid point's variables (or of [z_0 | z_N] for endpoints):
//   y = A z + b,   A ∈ R^{m×n} sparse (given as triplets),  b ∈ R^m;   ∂y/∂z = A,  ∂²y/∂z² = 0.
// Typical uses: dynamics of implicit-derivative states (ẋ = ζ), linear path constraints,
// endpoint links such as a_0 − e_0 = 0.
#include <vector>

#include "ocp/ocp_function.hpp"

namespace musco {

struct LinearTerm {
  int row = 0;
  int col = 0;
  double coefficient = 0;
};

class LinearFunction : public OcpFunction {
 public:
  bool dependsOnTime() const override { return false; }
  /// Throws musco::Error if a (row, col) repeats or lies outside m × n; b empty means 0.
  LinearFunction(std::string name, int numInputs, int numOutputs, std::vector<LinearTerm> terms,
                 std::vector<double> offset = {});

  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override {}

 private:
  std::vector<LinearTerm> terms_;
  std::vector<double> offset_;
};

}  // namespace musco

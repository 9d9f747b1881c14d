#pragma once
// Deviation of chosen variables from a reference at each grid point, as a path constraint
// (a tracking goal's hard form: with bounds ±ε the variables follow the reference within ε):
//   g_j(z; k) = z_{c_j} − r_j(t_k),   j = 0..m−1,   ∂g_j/∂z_{c_j} = 1,   no Hessian.
// The reference is given at the grid's points (G × m, row k for grid point k), so the problem
// must be transcribed on that grid, and the constraint depends on time (fixed final time).
#include <Eigen/Core>
#include <vector>

#include "ocp/ocp_function.hpp"

namespace musco {

class StateDeviationConstraint : public OcpFunction {
 public:
  /// `columns` (m distinct columns of z), `reference` (G × m), `names` (m, for messages). Throws
  /// musco::Error when the sizes disagree or a column repeats or lies outside [0, numInputs).
  StateDeviationConstraint(std::string name, int numInputs, std::vector<int> columns,
                           Eigen::MatrixXd reference, std::vector<std::string> names);

  std::string getOutputName(int i) const override { return names_[i]; }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext&, const double*, const double*, double*) const override {}

 private:
  std::vector<int> columns_;
  Eigen::MatrixXd reference_;
  std::vector<std::string> names_;
};

}  // namespace musco

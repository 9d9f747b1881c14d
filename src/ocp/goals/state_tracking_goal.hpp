#pragma once
// Tracking of reference state trajectories (Moco's MocoStateTrackingGoal): the integrand
//   L(z; k) = Σ_j w_j (z_{c_j} − r_j(t_k))²,        j = 0..m−1,
//   ∂L/∂z_{c_j} = 2 w_j (z_{c_j} − r_j(t_k)),   ∂²L/∂z_{c_j}² = 2 w_j   (Hessian diagonal)
// at grid point k, with r_j(t_k) the reference of column c_j at the grid's times, evaluated
// before the transcription exists (Moco splines its reference table with a GCV spline of degree
// 5; src/solve does the same) and given here as a G × m matrix, row k for grid point k. Inputs:
// the n_z point variables; output: L (scalar). The reference is indexed by grid point, so the
// problem must be transcribed on the grid it was evaluated on (OcpProblem::setGridTimes), and
// the goal depends on time (not usable with a free final time).
#include <Eigen/Core>
#include <vector>

#include "ocp/ocp_function.hpp"

namespace musco {

class StateTrackingGoal : public OcpFunction {
 public:
  /// `columns` (m distinct columns of z), `weights` (m), `reference` (G × m). Throws
  /// musco::Error when the sizes disagree or a column repeats or lies outside [0, numInputs).
  StateTrackingGoal(std::string name, int numInputs, std::vector<int> columns,
                    std::vector<double> weights, Eigen::MatrixXd reference);

  int numGridPoints() const { return static_cast<int>(reference_.rows()); }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  std::vector<int> columns_;
  std::vector<double> weights_;
  Eigen::MatrixXd reference_;
};

}  // namespace musco

#pragma once
// Implicit multibody dynamics (theory guide: the residual of the equations of motion as a path
// constraint, with the accelerations υ as algebraic variables; problem.md §2): for the model's
// independent coordinates I,
//   r(q, u, υ, x) = C_Iᵀ τ_ID(q, u, C_I υ + ċ) − Q(q, x) = M_r(q) υ + C_Iᵀ τ_ID(q, u, ċ) − Q(q, x)
// (n rows, N·m or N), enforced = 0 at every grid point (midpoints included), with the dynamics
// rows q̇ = u, u̇ = υ linear (ocp/linear_function). Inputs: the n_z point variables; `accelerations`
// the columns of υ (per independent coordinate).
// Derivatives: ∂r/∂υ = M_r (exact: r is affine in υ; columns by differencing the affine inverse
// dynamics, r(e_j) − r(0)), ∂r/∂x_a = −F_a C_Iᵀ e_c (exact), ∂r/∂q and ∂r/∂u by central
// differences through Simbody; the Hessian by second-order central differences over the pairs
// that can be nonzero (υ–υ, x–x, υ–x, u–υ and u–x vanish). Evaluation is serialised by a mutex.
#include <mutex>

#include "dynamics/multibody_evaluator.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

class MultibodyImplicitResidual : public OcpFunction {
 public:
  MultibodyImplicitResidual(const SimbodyModel& model, std::vector<int> independent,
                            const Eigen::VectorXd& lockedValues, int numInputs,
                            MultibodyColumns columns, std::vector<int> accelerations,
                            std::vector<CoordinateActuation> actuators,
                            const AppliedLoads* loads = nullptr);

  bool dependsOnTime() const override { return dependsOnTime_; }
  std::string getOutputName(int i) const override { return evaluator_.coordinateName(i); }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  void calcResidual(double t, const double* z, Eigen::VectorXd& r) const;

  bool dependsOnTime_;
  int n_;
  std::vector<int> accelerations_, differenced_;
  std::vector<std::pair<int, int>> hessianPairs_;
  mutable std::mutex mutex_;
  mutable MultibodyEvaluator evaluator_;
  mutable Eigen::VectorXd r_, plus_, minus_, upsilon_, zero_, column_;
  mutable Eigen::MatrixXd block_;
  mutable std::vector<double> z_;
};

}  // namespace musco

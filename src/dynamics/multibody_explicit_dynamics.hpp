#pragma once
// Explicit multibody dynamics of a Simbody model as the dynamics rows of an optimal control
// problem (theory guide: q̇ = u, M(q) u̇ = f_app − f_inertial; problem.md §2), for the model's
// independent coordinates I (couplers and locked coordinates eliminated exactly, as
// model/forward_dynamics.hpp does):
//   y = [ q̇_I ; u̇_I ] = [ u_I ; M_r(q)⁻¹ (Σ_a x_a F_a C_Iᵀ e_{c(a)} − C_Iᵀ τ_ID(q, u)) ]   (2n
//   rows)
// where x_a are CoordinateActuator controls (optimal force F_a on coordinate c(a)), τ_ID the
// inverse dynamics with u̇_I = 0 (gravity, velocity products, external loads if given). Inputs:
// the n_z point variables; `columns` say where q_I, u_I and each control sit in z.
// Derivatives (problem.md §2: Simbody terms by finite differences with known structure):
//   ∂q̇/∂u = I;  ∂u̇/∂x_a = M_r⁻¹ F_a C_Iᵀ e_c  (exact: u̇ is affine in the controls);
//   ∂u̇/∂q, ∂u̇/∂u by central differences through Simbody, step δ·max(1, |z_j|), δ = 1e-6;
//   the Hessian (dense over q, u, x; x–x blocks are exactly 0) by second-order central
//   differences of u̇, step 1e-4: for the exact-Hessian option. Problems use Ipopt's
//   limited-memory Hessian by default (Moco's default for multibody problems).
// Evaluation holds one ForwardDynamics workspace behind a mutex: calls are serialised.
#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <vector>

#include "model/forward_dynamics.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

class AppliedLoads;

struct CoordinateActuation {
  int coordinate = -1;      ///< ModelSpec coordinate index
  double optimalForce = 1;  ///< N·m or N per unit control
  int column = -1;          ///< the control's column in z
};

struct MultibodyColumns {
  std::vector<int> q, u;  ///< per independent coordinate, its value's and speed's column in z
};

class MultibodyExplicitDynamics : public OcpFunction {
 public:
  /// `independent`: ModelSpec indices of I (ForwardDynamics' rules); `lockedValues`: values of
  /// locked coordinates (size numCoordinates). The model (and loads) must outlive this.
  MultibodyExplicitDynamics(const SimbodyModel& model, std::vector<int> independent,
                            const Eigen::VectorXd& lockedValues, int numInputs,
                            MultibodyColumns columns, std::vector<CoordinateActuation> actuators,
                            const AppliedLoads* loads = nullptr);

  bool dependsOnTime() const override { return loads_ != nullptr; }
  std::string getOutputName(int i) const override;
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  /// u̇_I at z (with the lock held).
  void calcAccelerationsLocked(double t, const double* z, Eigen::Ref<Eigen::VectorXd> udot) const;

  const SimbodyModel& model_;
  const AppliedLoads* loads_;
  MultibodyColumns columns_;
  std::vector<CoordinateActuation> actuators_;
  std::vector<int> fdColumns_;  ///< q then u columns, differenced
  int n_;
  mutable std::mutex mutex_;
  mutable std::unique_ptr<ForwardDynamics> fd_;
  mutable Eigen::VectorXd q_, u_, Q_, unit_, udot_, plus_, minus_, pp_, pm_, mp_, mm_;
  mutable std::vector<double> z_;
  // Hessian entries (pattern order): the pair of columns each one differentiates.
  std::vector<std::pair<int, int>> hessianPairs_;
};

}  // namespace musco

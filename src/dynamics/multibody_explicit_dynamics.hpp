#pragma once
// Explicit multibody dynamics of a Simbody model as the dynamics rows of an optimal control
// problem (theory guide: q̇ = u, M(q) u̇ = f_app − f_inertial; problem.md §2), for the model's
// independent coordinates I (couplers and locked coordinates eliminated exactly, as
// model/forward_dynamics.hpp does):
//   y = [ q̇_I ; u̇_I ] = [ u_I ; M_r(q)⁻¹ (Q(q, x) − C_Iᵀ τ_ID(q, u, ċ)) ]          (2n rows)
// (rows in that order, or wherever MultibodyColumns::qdotRows/udotRows put them: Moco's state
// order interleaves value and speed per coordinate)
// with Q the CoordinateActuator forces (dynamics/multibody_evaluator.hpp) and τ_ID the inverse
// dynamics at u̇_I = 0 (gravity, velocity products, external loads if given). Inputs: the n_z
// point variables.
// Derivatives (problem.md §2: Simbody terms by finite differences with known structure):
//   ∂q̇/∂u = I;  ∂u̇/∂x_a = M_r⁻¹ F_a C_Iᵀ e_c, and for a muscle's linear variable (F̃T or a)
//   ∂u̇/∂z_m = M_r⁻¹ r_{I,m} ∂F_T,m/∂z_m  (exact: u̇ is affine in these force columns);
//   ∂u̇/∂q, ∂u̇/∂u by central differences through Simbody (dynamics/finite_differences.hpp);
//   the Hessian (dense over q, u, x; x–x blocks are exactly 0) by second-order central
//   differences of u̇, for the exact-Hessian option. Each call evaluates on a workspace of its own
// from a pool (dynamics/evaluator_workspace.hpp), so grid points evaluate in parallel.
// Body masses as parameters (dynamics/body_mass_parameters.hpp): u̇ = M_r(m)⁻¹(Q − b(m)), the
// control columns M_r(m)⁻¹ F_a C_Iᵀ e_c and the mass columns −M_r(m)⁻¹ d_p(u̇), both exact; the
// Hessian over q, u, x and m (x–x blocks 0) by second differences.
#include "common/workspace_pool.hpp"
#include "dynamics/body_mass_parameters.hpp"
#include "dynamics/evaluator_workspace.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

class MultibodyExplicitDynamics : public OcpFunction {
 public:
  /// `independent`: ModelSpec indices of I (ForwardDynamics' rules); `lockedValues`: values of
  /// locked coordinates (size numCoordinates). The model (and loads) must outlive this.
  MultibodyExplicitDynamics(const SimbodyModel& model, std::vector<int> independent,
                            const Eigen::VectorXd& lockedValues, int numInputs,
                            MultibodyColumns columns, std::vector<CoordinateActuation> actuators,
                            const AppliedLoads* loads = nullptr,
                            std::vector<BodyMassParameter> masses = {});
  /// From a prepared evaluator (muscles, body masses, constraints set).
  MultibodyExplicitDynamics(MultibodyEvaluator evaluator, int numInputs);

  bool dependsOnTime() const override { return dependsOnTime_; }
  std::string getOutputName(int i) const override;
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  void calcAccelerations(MultibodyEvaluator& e, double t, const double* z,
                         Eigen::VectorXd& udot) const;

  bool dependsOnTime_;
  int n_;
  std::vector<int> qdotRow_, udotRow_;  ///< output row of q̇_i, u̇_i
  std::vector<int> differenced_;        ///< q then u columns
  std::vector<std::pair<int, int>> hessianPairs_;
  MultibodyEvaluator evaluator_;  ///< the prototype of the workspaces' clones, never evaluated
  /// y: u̇, block: n × 2n (q, u columns), scratch[0]: the u̇ rows' weights.
  WorkspacePool<EvaluatorWorkspace> pool_;
};

}  // namespace musco

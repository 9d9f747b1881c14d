#pragma once
// Implicit multibody dynamics (theory guide: the residual of the equations of motion as a path
// constraint, with the accelerations υ as algebraic variables; problem.md §2): for the model's
// independent coordinates I, with holonomic constraints G and their multipliers λ when given,
//   r(q, u, υ, λ, x) = C_Iᵀ τ_ID(q, u, C_I υ + ċ) + G(q)ᵀ λ − Q(q, x)
//                    = M_r(q) υ + C_Iᵀ τ_ID(q, u, ċ) + G(q)ᵀ λ − Q(q, x)     (n rows, N·m or N)
// enforced = 0 at every grid point (midpoints included), with the dynamics rows q̇ = u, u̇ = υ
// linear (ocp/linear_function). Inputs: the n_z point variables.
// With body masses as parameters (the evaluator's BodyMassParameters) r gains
// Σ_p (m_p − m_p⁰) d_p(q, u, υ) (dynamics/body_mass_parameters.hpp).
// Derivatives (dynamics/simbody_function.hpp): r is affine in (υ, λ, x, muscles' F̃T or a):
// ∂r/∂υ = M_r (columns by differencing the affine inverse dynamics, exact), ∂r/∂λ = Gᵀ,
// ∂r/∂x_a = −F_a C_Iᵀ e_c, ∂r/∂z_m = −r_{I,m} ∂F_T,m/∂z_m (dynamics/muscle_forces.hpp),
// ∂r/∂m_p = d_p (exact); ∂r/∂q and ∂r/∂u by central differences through Simbody; u–(υ, λ, x,
// F̃T) second derivatives vanish (a rigid tendon's activation column keeps its u pairs: its gain
// depends on vMT), m–υ ones do not (d_p is affine in υ), m–(λ, x, m) ones do.
#include "dynamics/simbody_function.hpp"

namespace musco {

class MultibodyImplicitResidual : public SimbodyFunction {
 public:
  /// `accelerations`: the columns of υ (per independent coordinate); `multipliers`: the columns
  /// of λ (one per constraint row of `evaluator`, empty without constraints).
  MultibodyImplicitResidual(MultibodyEvaluator evaluator, int numInputs,
                            std::vector<int> accelerations, std::vector<int> multipliers = {});
  /// Without constraints (the common case).
  MultibodyImplicitResidual(const SimbodyModel& model, std::vector<int> independent,
                            const Eigen::VectorXd& lockedValues, int numInputs,
                            MultibodyColumns columns, std::vector<int> accelerations,
                            std::vector<CoordinateActuation> actuators,
                            const AppliedLoads* loads = nullptr);

  std::string getOutputName(int i) const override { return evaluator().coordinateName(i); }

 protected:
  void evaluate(Workspace& ws, double t, const double* z, Eigen::VectorXd& r) const override;
  void evaluateLinearColumns(Workspace& ws, double t, const double* z,
                             Eigen::MatrixXd& out) const override;

 private:
  static Columns columnsOf(const MultibodyEvaluator& e, const std::vector<int>& accelerations,
                           const std::vector<int>& multipliers);
  // `evaluator` is an rvalue reference so that `columns` can be computed from it before it is
  // moved into the base.
  MultibodyImplicitResidual(MultibodyEvaluator&& evaluator, int numInputs,
                            const std::vector<int>& accelerations,
                            const std::vector<int>& multipliers, Columns columns);

  /// Workspace::scratch: υ, then the base, column and reduced buffers (n_I each).
  enum Scratch { kUpsilon, kBase, kColumn, kReduced };
  /// r holds C_Iᵀ τ_ID(q, u, υ; m⁰) at υ = ws's kUpsilon (the state set): adds
  /// Σ_p (m_p − m_p⁰) d_p.
  void addMassTerms(Workspace& ws, const double* z, Eigen::VectorXd& r) const;

  int n_;
  std::vector<int> accelerations_, multipliers_, masses_;
};

}  // namespace musco

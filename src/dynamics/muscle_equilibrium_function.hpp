#pragma once
// The implicit tendon-compliance path constraint of the full-dynamics path (issue 12 item 1):
// one row per compliant-tendon muscle m of the evaluator, in newtons,
//   c_m(q, u, a_m, F̃T_m, ζ_m) = Fmax,m R_m(lMT_m(q), vMT_m(q, u), a_m, F̃T_m, ζ_m)
// with R the DeGrooteFregly2016 equilibrium residual (muscle/degroote_fregly_muscle.hpp;
// newtons for the reason inverse/tendon_equilibrium_function.hpp gives) and lMT, vMT from the
// muscle's path at the state (dynamics/muscle_forces.hpp), ζ_m = dF̃T_m/dt an algebraic
// variable. The prescribed-kinematics version is the same R with lMT, vMT constants.
// Derivatives: ∂c/∂(a, F̃T, ζ) exact (Fmax times R's gradient, forward-mode duals); ∂c/∂q and
// ∂c/∂u by central differences through Simbody and the path (dynamics/finite_differences.hpp).
// Hessian (the exact-Hessian option): the 3×3 (a, F̃T, ζ) block of each row exact; q/u–(a, F̃T,
// ζ) pairs by central differences (step 1e-6) of that exact gradient; q/u–q/u pairs by second
// differences of wᵀc (step 1e-5); pairs of two muscles' variables vanish.
// Each call evaluates on a workspace of its own from a pool (dynamics/evaluator_workspace.hpp),
// so grid points evaluate in parallel.
#include <array>

#include "common/workspace_pool.hpp"
#include "dynamics/evaluator_workspace.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

class MuscleEquilibriumFunction : public OcpFunction {
 public:
  /// `evaluator` with muscles set; `tendonForceDerivatives`: the column of ζ_m per compliant
  /// muscle, in the order of the evaluator's muscles. Throws Error on a count mismatch.
  MuscleEquilibriumFunction(MultibodyEvaluator evaluator, int numInputs,
                            std::vector<int> tendonForceDerivatives);

  bool dependsOnTime() const override { return false; }
  std::string getOutputName(int i) const override;
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  struct Row {
    int muscle;   ///< in the evaluator's muscles
    int cols[3];  ///< a, F̃T, ζ
  };
  void evaluate(MultibodyEvaluator& e, const double* z, Eigen::VectorXd& c) const;
  /// visit(row, Fmax, ∂R/∂(a, F̃T, ζ), its 3×3 Hessian) per row at z, on `e`.
  template <typename Visit>
  void forEachRowPartials(MultibodyEvaluator& e, const double* z, Visit&& visit) const;

  std::vector<Row> rows_;
  std::vector<int> differenced_;  ///< q then u
  /// Hessian entries: differenced pairs (in order), then per row its exact 3×3 lower block.
  std::vector<std::pair<int, int>> differencedPairs_;
  std::vector<std::array<int, 6>> exactEntries_;  ///< per row: entry of (i, j), i ≥ j, or −1
  /// Per differenced column, per row: the entries of (that column, a/F̃T/ζ of the row).
  std::vector<std::vector<std::array<int, 3>>> mixedEntries_;
  MultibodyEvaluator evaluator_;  ///< the prototype of the workspaces' clones, never evaluated
  WorkspacePool<EvaluatorWorkspace> pool_;  ///< y: c; block: rows × (q, u)
};

}  // namespace musco

#pragma once
// The per-frame problem of static optimization (../shared/docs/opensim-algorithms.md §5.3):
//   minimise  Σ_j |x_j|^p        subject to  A x = b,   l ≤ x ≤ u          (p > 1)
// with A (E × n) the generalized force of a unit control of each actuator, b (E) the net
// generalized force to produce. Solved through its Lagrangian dual, which is concave, smooth
// (C¹) and E-dimensional:
//   φ(λ) = λᵀb + Σ_j min_{l_j ≤ x_j ≤ u_j} ( |x_j|^p − s_j x_j ),   s = Aᵀλ,
//   x_j(λ) = clamp( sgn(s_j) (|s_j|/p)^{1/(p−1)}, l_j, u_j )       (the inner minimiser),
//   ∇φ = b − A x(λ),   ∂²φ = −A W Aᵀ,  W = diag(∂x_j/∂s_j) = 1/(p(p−1)|x_j|^{p−2}) if free,
//   0 at a bound.
// Newton ascent on φ: (A W Aᵀ + δI) Δ = b − A x(λ), λ ← λ + tΔ, t from Armijo backtracking on φ.
// For p = 2 this is a semismooth Newton (active-set) method that stops after finitely many
// steps once the active set settles. For p ≠ 2, W uses |x_j| ≥ kWeightFloor (any positive W
// gives an ascent direction) and the solve starts from the p = 2 multipliers. Every iterate
// satisfies the bounds and the stationarity of the Lagrangian over the box exactly; the stop
// test is the equality residual ‖A x − b‖_∞ ≤ tolerance·(1 + ‖b‖_∞). If the equations cannot
// be met within the bounds, φ is unbounded and the solve stops after maxIterations with
// converged = false and the last x (as OpenSim records its last iterate).
//
// KKT at the solution (what the tests check): A x = b; ∇f(x) − Aᵀλ = μ with μ_j ≥ 0 if
// x_j = l_j, μ_j ≤ 0 if x_j = u_j, μ_j = 0 otherwise.
#include <Eigen/Dense>

namespace musco {

struct EffortSolverOptions {
  double exponent = 2.0;     ///< p > 1
  double tolerance = 1e-10;  ///< relative equality residual
  int maxIterations = 200;
};

struct EffortSolverStatus {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  ///< ‖A x − b‖_∞ at the returned x (units of b)
};

/// Scratch memory sized on first use; one per thread.
struct EffortSolverWorkspace {
  Eigen::VectorXd s, w, g, step, trialLambda, trialX, ax;
  Eigen::MatrixXd aw, hessian;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
};

/// |x|^p, the per-actuator cost.
double calcEffort(double x, double exponent);

/// Solves for x (resized to n) and the multipliers λ (size E: used as the starting point if it
/// has size E, else started at 0). Bounds may be ±∞; requires l ≤ u and p > 1 (musco::Error
/// otherwise).
EffortSolverStatus solveEffortProblem(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                      const EffortSolverOptions& options, EffortSolverWorkspace& ws,
                                      Eigen::VectorXd& x, Eigen::VectorXd& lambda);

}  // namespace musco

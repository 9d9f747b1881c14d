#pragma once
// A static-optimization initial guess for the muscle redundancy problem, on its own grid and
// from its own precomputed data (MuscleRedundancyData; no Simbody). At every grid point k, with
// the DeGrooteFregly2016 rigid-tendon coefficients F_T,m(a) = F̂_m a + F⁰_m
// (calcRigidTendonForceCoefficients at lMT, vMT of that point):
//   minimise  Σ_m a_m² + Σ_a w_a x_a²
//   subject to Σ_m r_em (F̂_m a_m + F⁰_m) + Σ_a g_ea x_a = τ_net,e   (every balanced coordinate)
//              a_m ∈ [min_control, max_control],  x_a ∈ the actuator's control limits
// (static_optimization/effort_solver.hpp with p = 2; the weights by the change of variable y_a =
// √w_a x_a; w_a ≤ 0 counts as 1e-6). The compliant-tendon muscles use the rigid-tendon force as an
// approximation, then get F̃T at the tendon equilibrium of their activation (ζ = 0; 0 where
// none exists in [0, 5]). Points whose equations cannot be met within the bounds keep the
// solver's last iterate. Returns the G × n_z trajectory of MuscleRedundancyProblem's layout:
// excitation = activation = a_m, x_a, F̃T; ζ = 0.
#include <Eigen/Core>

namespace musco {

class MuscleRedundancyProblem;

struct StaticOptimizationGuessReport {
  int numGridPoints = 0;
  int numUnconverged = 0;      ///< points where the balance could not be met within bounds
  double worstResidual = 0.0;  ///< ‖force-balance residual‖_∞ over all points (N·m or N)
};

Eigen::MatrixXd staticOptimizationGuess(const MuscleRedundancyProblem& problem,
                                        StaticOptimizationGuessReport* report = nullptr);

}  // namespace musco

#pragma once
// The [constraints.<name>] tables of a problem file as holonomic constraints with multipliers
// (theory guide, "Kinematic constraints"; issue #12 item 2), on the implicit multibody dynamics:
//   variables   λ per constraint row, /constraintset/<name>/lambda_<k>, in [−1000, 1000]
//               (Moco's default multiplier bounds), at every grid point; with Hermite–Simpson
//               also γ̄ per row, /constraintset/<name>/gamma_<k>, in [−0.1, 0.1] (Moco's
//               velocity-correction bounds), at interval midpoints only;
//   residual    M_r υ + C_Iᵀ τ_ID + G(q)ᵀ λ − Q = 0 (dynamics/multibody_implicit_residual.hpp);
//   trapezoidal φ(q) = 0 at mesh points;
//   Hermite–Simpson  φ = 0 at mesh points and midpoints, φ̇ = G u = 0 and φ̈ = G υ + Ġ u = 0 at
//               mesh points, and G(q̄)ᵀ γ̄ added to the midpoint q interpolation (the decision
//               recorded in tests/dynamics/kinematic_constraint_test.cpp: without φ(q̄) = 0, γ̄
//               let the midpoints leave the manifold).
// The constraints are PointOnLine (dynamics/point_on_line.hpp): a body's station held on a line
// fixed in ground. Explicit mode takes none (an InputError says so).
#include <functional>
#include <vector>

#include "dynamics/multibody_evaluator.hpp"
#include "ocp/ocp_problem.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_model.hpp"

namespace musco {

struct SolveConstraints {
  std::vector<PointOnLine> lines;
  std::vector<int> multipliers, corrections;  ///< λ and γ̄ columns in z (γ̄: Hermite–Simpson)
};

/// Adds λ (and γ̄) as algebraic variables, after the accelerations and before any parameter.
/// Throws InputError (the problem file, line and key) for an unknown body or explicit mode.
SolveConstraints addConstraintVariables(const ProblemFile& p, const SolveModel& m, OcpProblem& ocp);

/// Adds the constraint levels and the midpoint correction; `evaluator()` makes an evaluator of
/// the problem's model, columns and constraints (one per function); `q`: the q states' columns.
void addConstraintFunctions(const ProblemFile& p, const SolveConstraints& c,
                            const std::function<MultibodyEvaluator()>& evaluator,
                            const std::vector<int>& q, const std::vector<int>& accelerations,
                            OcpProblem& ocp);

}  // namespace musco

#pragma once
// The [path-constraints.<name>] tables of a problem file (theory guide: g_L ≤ g(t, y, x, λ, p)
// ≤ g_U at the grid points), so far linear ones over the point variables,
//   lo ≤ Σ_j c_j z_j ≤ hi        at every mesh point; with `at-midpoints = true` also at the
//                                 Hermite–Simpson interval midpoints
// (ocp/linear_function.hpp: exact, no Hessian). Variables are named by their paths: states,
// controls, implicit accelerations, multipliers. An unknown path is an InputError naming the
// file, line and key.
#include "ocp/ocp_problem.hpp"
#include "solve/problem_file.hpp"

namespace musco {

/// Call once every variable of `ocp` exists.
void addPathConstraints(const ProblemFile& p, OcpProblem& ocp);

}  // namespace musco

#pragma once
// The [parameters] table of a problem file: time-invariant variables of the OcpProblem
// (VariableKind::Parameter, held constant by the transcription's continuity rows). Supported:
//   "/bodyset/<body>/mass" = { bounds = [lo, hi], guess = g }     (kg; guess: the midpoint)
// the body's mass with its mass centre and inertia per unit mass held, entering the multibody
// dynamics (explicit) or residual (implicit) at every grid point
// (dynamics/body_mass_parameters.hpp). Anything else is an InputError naming the file, line and
// key.
#include <vector>

#include "dynamics/body_mass_parameters.hpp"
#include "ocp/ocp_problem.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_model.hpp"

namespace musco {

/// Adds the parameters to `ocp` in the file's order (before the final time's, when free) and
/// returns the body masses with their columns in z; call after the states, controls and
/// algebraic variables are added.
std::vector<BodyMassParameter> addParameters(const ProblemFile& p, const SolveModel& m,
                                             OcpProblem& ocp);

}  // namespace musco

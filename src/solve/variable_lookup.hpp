#pragma once
// The problem's variables by their paths, for the problem-file readers that name them (goals,
// path constraints).
#include <string>
#include <vector>

#include "ocp/ocp_problem.hpp"

namespace musco {

/// The column in z of the variable of one of `kinds` named `path`, or −1.
int findVariable(const OcpProblem& ocp, const std::string& path,
                 const std::vector<VariableKind>& kinds = {VariableKind::State,
                                                           VariableKind::Control});
/// What an algebraic variable is, by its path: an implicit acceleration
/// /jointset/<joint>/<coord>/accel, a multiplier /constraintset/<name>/lambda_<k>, a velocity
/// correction /constraintset/<name>/gamma_<k> (solve/solve_constraints.hpp).
enum class AlgebraicRole { Acceleration, Multiplier, VelocityCorrection, Other };
AlgebraicRole algebraicRole(const std::string& path);
/// The columns in z of the algebraic variables of `role`.
std::vector<int> algebraicColumns(const OcpProblem& ocp, AlgebraicRole role);

/// The names of the variables of `kinds`, comma-separated, for messages.
std::string listVariables(const OcpProblem& ocp, const std::vector<VariableKind>& kinds);

}  // namespace musco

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
/// The names of the variables of `kinds`, comma-separated, for messages.
std::string listVariables(const OcpProblem& ocp, const std::vector<VariableKind>& kinds);

}  // namespace musco

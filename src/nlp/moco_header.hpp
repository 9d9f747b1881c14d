#pragma once
// The header lines of a solution as Moco writes a MocoTrajectory (problem.md §4), in Moco's order:
//   num_states num_controls num_multipliers num_derivatives num_parameters success status
//   objective num_iterations solver_duration objective_<term>…
// Numbers are the shortest text that reads back to the same double.
#include <string>
#include <utility>
#include <vector>

#include "nlp/solve_result.hpp"

namespace musco {

struct MocoHeaderCounts {
  int states = 0, controls = 0, multipliers = 0, derivatives = 0, parameters = 0;
};

/// `termNames`: one per objective term (empty: the terms' own names, SolveResult::objectiveTerms).
std::vector<std::pair<std::string, std::string>> makeMocoHeader(
    const SolveResult& result, const MocoHeaderCounts& counts,
    const std::vector<std::string>& termNames = {});

}  // namespace musco

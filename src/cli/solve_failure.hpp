#pragma once
// The message of a solve that did not succeed (musco inverse and musco solve): Ipopt's status,
// that the last iterate was written with success=false, and what to try for the usual causes.
#include <string>

#include "nlp/solve_result.hpp"

namespace musco::cli {

/// How the command spells its limits, for the suggestion: e.g. "--max-iterations" or
/// "[solver] max-iterations".
struct SolveLimitNames {
  std::string maxIterations, maxTime;
};

/// "the solve did not succeed (STATUS); the last iterate was written with success=false", then
/// the cause and a suggestion for the iteration and time limits, infeasibility, restoration
/// failure and invalid numbers (NaN or Inf from a problem function).
std::string describeSolveFailure(const SolveResult& result, const SolveLimitNames& names,
                                 int maxIterations, double maxTime);

}  // namespace musco::cli

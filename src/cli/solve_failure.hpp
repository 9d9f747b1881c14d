#pragma once
// The message of a solve that did not succeed (musco inverse and musco solve): Ipopt's status,
// that the last iterate was written with success=false, and what to try for the usual causes.
#include <string>

#include "nlp/solve_result.hpp"
#include "transcription/transcription.hpp"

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

/// "\nother constraints the last iterate violates most:" and up to five constraint groups the
/// iterate x violates by more than `tolerance`, worst first, each with its worst violation, row
/// count and time span; groups whose description starts with `skip` are left out (described
/// otherwise by the caller). Empty when none.
std::string describeViolatedConstraints(const Transcription& transcription,
                                        const Eigen::VectorXd& x, double tolerance,
                                        const std::string& skip = "");

}  // namespace musco::cli

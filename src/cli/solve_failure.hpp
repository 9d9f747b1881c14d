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

/// The suggestion of musco inverse and musco track: excitations and activations at 1 are
/// muscles that cannot give more.
inline constexpr const char* kMusclesAtBoundsSuggestion =
    "muscles held at full excitation or activation cannot give more: add reserve actuators "
    "(--reserves N·m, --reserves-all-coordinates, or an --actuators file), raise "
    "--reserve-bound, or check the muscles' max_isometric_force and the data";

/// "\nvariables the last iterate holds at a bound:" and up to eight groups (variable, side),
/// most grid points first, each with the bound, its grid points and time span ("and N more"
/// beyond), then "\n" +
/// `suggestion` (what to change when these bounds are what the problem cannot get past). A
/// variable counts as at its bound within 1e-3 of its range (transcription/variables_at_bounds).
/// Empty when none.
std::string describeVariablesAtBounds(const Transcription& transcription, const Eigen::VectorXd& x,
                                      const std::string& suggestion);

}  // namespace musco::cli

#pragma once
// `musco verify --problem PROBLEM.toml --solution SOL.sto`: a `musco solve` solution checked by
// forward integration of the whole model from the solution's initial state with its controls
// (verify/solve_forward_problem.hpp), each state's drift from the solution's trajectory
// reported (summary on stdout, JSON written atomically) and judged against the drift tolerance
// (verify/drift_verdict.hpp).
#include <string>

#include "cli/verification.hpp"
#include "verify/drift_verdict.hpp"
#include "verify/forward_problem.hpp"
#include "verify/forward_simulation.hpp"

namespace musco::cli {

/// Default of --drift-tolerance (rad or m, rad/s or m/s), from what the bundled solve examples
/// measure (tests/cli/verify_solve_command_test.cpp; README, `musco verify`): converged, they
/// drift by their Hermite–Simpson error (measured: values ×1/16 per halving of the mesh),
/// at most 9.7e-3 rad/s (double pendulum, elbow speed, 20 intervals; values 8.4e-4 rad); with
/// the controls 1 % larger by at least 0.10 rad/s (double pendulum) and 1.7 rad/s (pendulum).
/// 0.02 sits 2× above the first and 5× below the second.
constexpr double kDefaultDriftTolerance = 0.02;

/// Returns kSuccess when the verdict passes, kFailed (failures on stderr) otherwise. InputError
/// (exit 2, nothing written) for a bad problem file, solution or plots folder.
int runSolveVerification(const std::string& problemFile, const std::string& solutionFile,
                         const std::string& jsonPath, const ForwardCliOptions& forward,
                         const std::string& plotsDir, double driftTolerance);

/// InputError unless the drift tolerance is positive and finite.
void checkDriftTolerance(double driftTolerance);

/// A full-dynamics solution's forward check, written nowhere: the forward simulation with
/// `options` (the muscle replay's integrator tolerances), its verdict against the drift
/// tolerance, the JSON report and the summary text the command prints before its verdict line.
struct SolutionVerification {
  ForwardReport report;
  DriftVerdict verdict;
  std::string json, summary;
};
SolutionVerification verifySolutionForward(const ForwardProblem& problem,
                                           const std::string& problemLabel,
                                           const std::string& solutionFile, ForwardOptions options,
                                           double driftTolerance);

/// The same check of any full-dynamics solution's forward problem (`musco track --verify`);
/// `problemLabel` names the problem in the report.
int runSolutionVerification(const ForwardProblem& problem, const std::string& problemLabel,
                            const std::string& solutionFile, const std::string& jsonPath,
                            const ForwardCliOptions& forward, const std::string& plotsDir,
                            double driftTolerance);

}  // namespace musco::cli

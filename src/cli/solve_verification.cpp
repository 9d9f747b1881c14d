#include "cli/solve_verification.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cli/command_registry.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/atomic_file.hpp"
#include "io/table_reader.hpp"
#include "verify/drift_verdict.hpp"
#include "verify/forward_simulation.hpp"
#include "verify/solve_forward_problem.hpp"
#include "verify/verify_plots.hpp"

namespace musco::cli {

int runSolveVerification(const std::string& problemFile, const std::string& solutionFile,
                         const std::string& jsonPath, const ForwardCliOptions& forward,
                         const std::string& plotsDir, double driftTolerance) {
  checkDriftTolerance(driftTolerance);
  checkOutputPath(jsonPath);
  const Table solution = readTable(solutionFile);
  const auto c = makeSolveForwardCase(problemFile, solutionFile, solution);
  return runSolutionVerification(c->problem, problemFile, solutionFile, jsonPath, forward, plotsDir,
                                 driftTolerance);
}

void checkDriftTolerance(double driftTolerance) {
  if (!(driftTolerance > 0) || !std::isfinite(driftTolerance))
    throw InputError(
        fmt::format("--drift-tolerance must be a positive number, got {}", driftTolerance));
}

SolutionVerification verifySolutionForward(const ForwardProblem& problem,
                                           const std::string& problemLabel,
                                           const std::string& solutionFile, ForwardOptions options,
                                           double driftTolerance) {
  // The muscle replay's tolerances, not --forward's 1e-6: these models are small, and an
  // open-loop swing-up ends on an unstable equilibrium that amplifies local errors ~10^4-fold.
  options.tolerances = IntegratorTolerances{};
  SolutionVerification v;
  v.report = simulateForward(problem, options);
  v.verdict = judgeDrift(v.report, driftTolerance);
  v.json = toJson(v.verdict, v.report, problemLabel, solutionFile) + "\n";
  v.summary = formatSummary(v.report);
  return v;
}

int runSolutionVerification(const ForwardProblem& problem, const std::string& problemLabel,
                            const std::string& solutionFile, const std::string& jsonPath,
                            const ForwardCliOptions& forward, const std::string& plotsDir,
                            double driftTolerance) {
  if (!plotsDir.empty()) createPlotDirectory(plotsDir);
  const ForwardOptions options = makeForwardOptions(forward);
  progress(
      "verifying: forward simulation of {} coordinates, {} actuators and {} muscles from the "
      "solution's initial state{}",
      problem.numCoordinates(), problem.actuators.size(), problem.muscles.size(),
      options.track
          ? fmt::format(" with tracking gains KP {} KD {}", options.trackKp, options.trackKd)
          : std::string(" (open loop)"));
  const SolutionVerification v =
      verifySolutionForward(problem, problemLabel, solutionFile, options, driftTolerance);
  writeFileAtomically(jsonPath, v.json);
  std::string plot;
  if (!plotsDir.empty()) plot = writeDriftPlot(plotsDir, v.report);
  fmt::print("{}", v.summary);
  fmt::print("verification: {} (drift tolerance {:g}; report: {})\n",
             v.verdict.pass ? "pass" : "FAIL", driftTolerance, jsonPath);
  if (!plot.empty()) fmt::print("plots: {}\n", plot);
  if (v.verdict.pass) return kSuccess;
  for (const std::string& failure : v.verdict.failures) fmt::print(stderr, "error: {}\n", failure);
  return kFailed;
}

}  // namespace musco::cli

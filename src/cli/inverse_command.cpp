// `musco inverse`: the muscle redundancy problem with prescribed kinematics (MocoInverse's
// problem), solved by direct collocation with exact derivatives. Thin: options → library →
// tables and summary.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <memory>

#include "cli/command_registry.hpp"
#include "cli/html_report_file.hpp"
#include "cli/inverse_cli.hpp"
#include "cli/setup_writer.hpp"
#include "cli/solve_failure.hpp"
#include "cli/verification.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "inverse/emg_summary.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/solution_tables.hpp"
#include "io/atomic_file.hpp"
#include "io/table_writer.hpp"

namespace musco::cli {
namespace {

struct InverseCommandOptions {
  InverseProblemOptions problem;
  std::string output, outputs, verify, plots, report;
  std::string runOptions;  ///< for the report: every option as a setup file
  ForwardCliOptions forward;
  bool quiet = false;
  bool emgCompare = false;
};

/// Per channel: the scale factor and the correlations (inverse/emg_summary.hpp).
void printEmgSummary(const std::vector<EmgChannelSummary>& channels, bool compared) {
  if (channels.empty()) return;
  fmt::print(
      "EMG: scale factor s and correlation r of the excitations with the EMG, per "
      "channel{}\n",
      compared ? " (least effort: the same problem without EMG)" : "");
  for (const EmgChannelSummary& c : channels) {
    std::string muscles;
    for (const std::string& m : c.muscles) muscles += (muscles.empty() ? "" : "+") + m;
    fmt::print("  {:<20} {:<28} s = {:.4f}  r = {:.3f}", c.channel, "(" + muscles + ")", c.scale,
               c.correlation);
    if (compared) fmt::print("  (least effort r = {:.3f})", c.baselineCorrelation);
    fmt::print("\n");
  }
}

/// The worst force-balance residuals, by coordinate, for the message of a failed solve.
std::string describeWorstResiduals(const InverseCase& c, const Eigen::MatrixXd& residuals) {
  const MuscleRedundancyData& data = c.problem->getData();
  std::vector<std::pair<double, int>> worst;
  for (int e = 0; e < residuals.cols(); ++e) {
    Eigen::Index k;
    const double r = residuals.col(e).cwiseAbs().maxCoeff(&k);
    worst.push_back({r, e});
  }
  std::sort(worst.rbegin(), worst.rend());
  std::string text;
  for (size_t i = 0; i < worst.size() && i < 5 && worst[i].first > c.options.constraintTolerance;
       ++i) {
    const int e = worst[i].second;
    std::vector<double> times;
    for (int k = 0; k < residuals.rows(); ++k)
      if (std::abs(residuals(k, e)) > c.options.constraintTolerance) times.push_back(data.times[k]);
    text += fmt::format(
        "\n  {}: moment not matched by up to {:.4g} (N·m or N) at {} of {} grid "
        "times, {:.4f}–{:.4f} s",
        data.coordinateNames[e], worst[i].first, times.size(), residuals.rows(), times.front(),
        times.back());
  }
  return text;
}

int runInverse(InverseCommandOptions& o) {
  setQuiet(o.quiet);
  InverseOptions& in = o.problem.inverse;
  in.progress = !o.quiet;
  if (o.output.empty()) throw InputError("--output is required");
  if (!o.report.empty()) checkOutputPath(o.report);
  resolveInverseProblemOptions(o.problem);
  if (o.emgCompare && in.emg.file.empty()) throw InputError("--emg-compare needs --emg TABLE");
  const auto inverseCase = prepareInverse(in);
  const InverseCase& c = *inverseCase;
  for (const std::string& note : c.notes) progress("{}", note);
  const Transcription& tr = *c.transcription;
  progress("{} on {} intervals ({} grid points, {:.4g}–{:.4g} s): {} variables, {} constraints",
           toString(in.scheme), tr.getMesh().numIntervals, tr.getMesh().numGridPoints(), c.t0, c.t1,
           tr.numVariables(), tr.numConstraints());

  const InverseSolution solution = solveInverse(c);
  std::vector<EmgChannelSummary> emgSummary;
  if (c.problem->getEmg()) {
    if (o.emgCompare && solution.result.success) {
      progress("solving the same problem without EMG (--emg-compare)");
      const auto baselineCase = prepareInverse(withoutEmg(in));
      const InverseSolution baseline = solveInverse(*baselineCase);
      if (!baseline.result.success)
        warning(
            "the least-effort solve for --emg-compare failed ({}): its correlations are "
            "those of its last iterate",
            baseline.result.statusText);
      emgSummary = summarizeEmg(c, solution.trajectory, baselineCase.get(), &baseline.trajectory);
    } else {
      emgSummary = summarizeEmg(c, solution.trajectory);
    }
  }
  const auto writeStart = std::chrono::steady_clock::now();
  Table solutionTable = makeSolutionTable(c, solution);
  solutionTable.sourceFile = o.output;  // names it in the report
  writeTable(o.output, solutionTable);
  Table outputsTable;
  if (!o.outputs.empty() || !o.report.empty()) {
    outputsTable = makeOutputsTable(c, solution);
    outputsTable.sourceFile = o.outputs;
  }
  if (!o.outputs.empty()) writeTable(o.outputs, outputsTable);
  const double writeSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - writeStart).count();

  const SolveResult& r = solution.result;
  const MuscleRedundancyData& data = c.problem->getData();
  fmt::print("musco inverse: model '{}', {} muscles, {} other actuators, {} balanced coordinates\n",
             c.spec.name, c.problem->getMuscles().size(), c.problem->getActuators().size(),
             data.numCoordinates());
  for (const std::string& note : c.notes) fmt::print("  {}\n", note);
  fmt::print("transcription: {}, {} intervals of {:.4g} s on [{:.4g}, {:.4g}] s\n",
             toString(in.scheme), tr.getMesh().numIntervals, tr.getMesh().intervalLength(), c.t0,
             c.t1);
  fmt::print("ipopt: {} ({}), {} iterations, objective {:.10g} (scaled by {:.4g} for Ipopt)\n",
             r.statusText, r.success ? "success" : "FAILED", r.iterations, r.objective,
             r.objectiveScaling);
  for (const auto& [name, value] : r.objectiveTerms)
    fmt::print("  objective_{:<24} {:.10g}\n", name, value);
  printEmgSummary(emgSummary, o.emgCompare && r.success);

  // Largest actuator (reserve) generalized force.
  const MuscleLayout& layout = c.problem->getLayout();
  double largest = 0, when = 0;
  std::string which;
  for (size_t a = 0; a < c.actuatorIndices.size(); ++a) {
    const double optimalForce = c.spec.actuators[c.actuatorIndices[a]].optimalForce;
    for (int k = 0; k < data.numGridPoints(); ++k) {
      const double v = std::abs(solution.trajectory(k, layout.actuatorColumns[a]) * optimalForce);
      if (v > largest) {
        largest = v;
        when = data.times[k];
        which = c.problem->getActuators()[a].name;
      }
    }
  }
  if (!which.empty())
    fmt::print("largest actuator force: {:.6g} (N·m or N) by {} at {:.4f} s\n", largest, which,
               when);
  const Eigen::MatrixXd residuals = calcForceBalanceResiduals(c, solution.trajectory);
  fmt::print("worst force-balance residual: {:.3g} (N·m or N)\n",
             residuals.size() ? residuals.cwiseAbs().maxCoeff() : 0.0);
  fmt::print(
      "time: load {:.3f} s, precompute {:.3f} s, solve {:.3f} s ({:.2f} ms/iteration), "
      "write {:.3f} s\n",
      c.loadSeconds, c.precomputeSeconds, solution.solveSeconds,
      r.iterations ? 1e3 * r.solveTime / r.iterations : 0.0, writeSeconds);
  fmt::print("output: {}\n", o.output);
  if (!o.outputs.empty()) fmt::print("outputs: {}\n", o.outputs);
  // The page is written whatever the verdict: a failed solve or verification is worth a look.
  const auto writeReport = [&](int code) {
    if (!o.report.empty())
      writeSolveReport(o.report, solutionTable, r, &outputsTable, o.verify, o.runOptions);
    return code;
  };
  if (!r.success) {
    std::string message =
        describeSolveFailure(r, {"--max-iterations", "--max-time"}, in.maxIterations, in.maxTime);
    const std::string worst = describeWorstResiduals(c, residuals);
    // Stopped by a limit, the iterate is unfinished: its residuals say where it is, not what
    // cannot be done.
    const bool limited =
        r.status == SolveStatus::MaximumIterations || r.status == SolveStatus::MaximumTime;
    if (!worst.empty())
      message += (limited ? "\ncoordinates whose moments the last iterate does not match yet:"
                          : "\ncoordinates whose moments could not be matched (add or strengthen "
                            "reserves with --reserves, or check the data):") +
                 worst;
    // The force balance is described by coordinate above.
    message += describeViolatedConstraints(tr, tr.packTrajectory(solution.trajectory),
                                           c.options.constraintTolerance,
                                           "path '" + c.problem->getForceBalance().getName() + "'");
    message += describeVariablesAtBounds(tr, tr.packTrajectory(solution.trajectory),
                                         kMusclesAtBoundsSuggestion);
    std::fprintf(stderr, "error: %s\n", message.c_str());
    return writeReport(kFailed);
  }
  if (!o.verify.empty())
    return writeReport(runVerification(c, solution.trajectory, o.verify, o.forward, o.plots));
  return writeReport(kSuccess);
}

void addInverseCommand(CLI::App& app) {
  auto o = std::make_shared<InverseCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "inverse",
      "Muscle redundancy with prescribed kinematics (MocoInverse's problem): excitations, "
      "activations and tendon forces that reproduce the inverse-dynamics moments with least "
      "effort, by direct collocation");
  addInverseProblemOptions(cmd, o->problem);
  cmd->add_option("--output", o->output, "Solution table (.sto)")->required();
  cmd->add_option("--outputs", o->outputs, "Table of derived quantities (.sto)");
  CLI::Option* verify =
      cmd->add_option("--verify", o->verify,
                      "After solving, verify by forward integration and write this report (.json)");
  addForwardOptions(cmd, o->forward, verify);
  addPlotsOption(cmd, o->plots, verify);
  cmd->add_option("--report", o->report,
                  "Also write the HTML page of `musco report` (the solution, its outputs and, "
                  "with --verify, the verification)");
  cmd->add_flag("--emg-compare", o->emgCompare,
                "With --emg: also solve the problem without EMG (least effort) and print its "
                "correlations with the EMG beside the EMG-informed ones");
  cmd->add_flag("--quiet", o->quiet, "No progress messages");
  cmd->callback([o, cmd] {
    // The report's summary shows the run as a setup file (a solution file does not hold it).
    if (!o->report.empty()) o->runOptions = formatSetupFile(*cmd, o->report);
    setExitCode(runInverse(*o));
  });
}

}  // namespace

MUSCO_REGISTER_COMMAND(40, addInverseCommand);

}  // namespace musco::cli

// `musco track`: joint-kinematics tracking with real dynamics (MocoTrack's problem; issue 13,
// docs/track.md). Thin: options → library (track/track_case.hpp) → solution table and summary.
// The problem options are `musco inverse`'s (cli/inverse_cli.hpp), with --kinematics named
// --states-reference, Moco's tolerances 1e-2, and the guess and weights of MocoTrack.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>

#include "cli/command_registry.hpp"
#include "cli/html_report_file.hpp"
#include "cli/inverse_cli.hpp"
#include "cli/setup_writer.hpp"
#include "cli/solve_failure.hpp"
#include "cli/solve_verification.hpp"
#include "cli/track_forward_problem.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "io/atomic_file.hpp"
#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "track/track_case.hpp"
#include "transcription/constraint_violations.hpp"

namespace musco::cli {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

struct TrackCommandOptions {
  InverseProblemOptions problem;
  TrackOptions track;
  std::string dynamics = "explicit", output, outputs, verify, plots, report;
  std::string verifySolution;  ///< --verify-solution: replay this solution instead of solving
  std::string runOptions;      ///< for the report: every option as a setup file
  ForwardCliOptions forward;
  double driftTolerance = kDefaultDriftTolerance;
  std::vector<std::string> weights;  ///< PATH=W
  bool quiet = false;
};

std::vector<std::pair<std::string, double>> parseWeights(const std::vector<std::string>& items) {
  std::vector<std::pair<std::string, double>> weights;
  for (const std::string& item : items) {
    const size_t eq = item.rfind('=');
    double w = 0;
    size_t used = 0;
    bool ok = eq != std::string::npos && eq > 0 && eq + 1 < item.size();
    if (ok) {
      try {
        w = std::stod(item.substr(eq + 1), &used);
      } catch (const std::exception&) {
        ok = false;
      }
      ok = ok && used == item.size() - eq - 1;
    }
    if (!ok)
      throw InputError("--weight '" + item +
                       "': expected STATE=WEIGHT, e.g. /jointset/hip_r/hip_flexion_r/value=10");
    weights.push_back({item.substr(0, eq), w});
  }
  return weights;
}

void printSummary(const TrackCase& c, const SolveSolution& s, const std::string& output) {
  const InverseCase& ic = *c.inverse;
  const OcpProblem& ocp = *c.problem.ocp;
  const Transcription& tr = *c.problem.transcription;
  const SolveResult& r = s.result;
  fmt::print(
      "musco track: model '{}', {} coordinates tracked ({} states), {} muscles, {} other "
      "actuators, {} dynamics\n",
      ic.spec.name, c.problem.dynamics->numCoordinates(), ocp.numStates(),
      c.problem.dynamics->model().muscles.size(), c.problem.dynamics->model().actuators.size(),
      c.options.implicit ? "implicit" : "explicit");
  for (const std::string& note : c.notes) fmt::print("  {}\n", note);
  fmt::print("transcription: {}, {} intervals of {:.4g} s on [{:.4g}, {:.4g}] s\n",
             toString(ic.options.scheme), tr.getMesh().numIntervals, tr.getMesh().intervalLength(),
             ic.t0, ic.t1);
  fmt::print("ipopt: {} ({}), {} iterations, objective {:.10g} (hessian {})\n", r.statusText,
             r.success ? "success" : "FAILED", r.iterations, r.objective, c.options.hessian);
  for (const auto& [name, value] : r.objectiveTerms)
    fmt::print("  objective_{:<24} {:.10g}\n", name, value);
  fmt::print("tracking error (solution − reference at the {} grid points):\n", s.trajectory.rows());
  double worstDegrees = 0, worstCm = 0;
  for (const TrackingError& e : calcTrackingErrors(c, s.trajectory)) {
    const double scale = e.rotational ? kDegrees : 100.0;
    fmt::print("  {:<24} RMS {:8.4f} {}, max {:8.4f} {}\n", e.coordinate, scale * e.rms,
               e.rotational ? "deg" : "cm ", scale * e.max, e.rotational ? "deg" : "cm");
    (e.rotational ? worstDegrees : worstCm) =
        std::max(e.rotational ? worstDegrees : worstCm, scale * e.max);
  }
  fmt::print("worst tracking error: {:.4f} deg, {:.4f} cm\n", worstDegrees, worstCm);
  const std::vector<ActuatorEffort> efforts = calcActuatorEfforts(c, s.trajectory);
  if (!efforts.empty()) {
    fmt::print("actuator forces (reserves and residuals; N·m or N):\n");
    for (const ActuatorEffort& a : efforts)
      fmt::print("  {:<28} RMS {:10.4f}, max {:10.4f}\n", a.name, a.rms, a.max);
  }
  const std::vector<ConstraintViolation> worst = findConstraintViolations(tr, r.x, 0.0, 1);
  if (!worst.empty())
    fmt::print("worst constraint residual: {:.3g} ({})\n", worst.front().worst, worst.front().what);
  fmt::print("time: load {:.3f} s, precompute {:.3f} s, solve {:.3f} s ({:.2f} ms/iteration)\n",
             ic.loadSeconds, ic.precomputeSeconds, s.seconds,
             r.iterations ? 1e3 * r.solveTime / r.iterations : 0.0);
  fmt::print("output: {}\n", output);
}

/// The solution's forward simulation (`--verify`): cli/track_forward_problem.hpp.
/// `solutionFile`: the file the solution is (or was) written to, which the report names.
int verifyTrack(const TrackCase& c, const Table& solution, const std::string& solutionFile,
                const TrackCommandOptions& o) {
  return runSolutionVerification(makeTrackForwardProblem(c, solution, solutionFile),
                                 trackProblemLabel(c), solutionFile, o.verify, o.forward, o.plots,
                                 o.driftTolerance);
}

/// The text options into o.track (InputError naming the option when invalid).
void resolveTrackOptions(TrackCommandOptions& o) {
  resolveInverseProblemOptions(o.problem);
  if (o.dynamics != "explicit" && o.dynamics != "implicit")
    throw InputError("--dynamics: expected explicit or implicit, got '" + o.dynamics + "'");
  o.track.problem = o.problem.inverse;
  o.track.implicit = o.dynamics == "implicit";
  o.track.activationWeight = o.problem.inverse.minimizeActivations;
  o.track.weights = parseWeights(o.weights);
}

/// `--verify-solution SOL.sto --verify V.json`: a solution written earlier, replayed on the case
/// the same options build (its initial guess is not computed: the bounds stand in for it).
int verifyTrackSolution(TrackCommandOptions& o) {
  if (o.verify.empty())
    throw InputError("--verify-solution needs --verify FILE.json (where the report goes)");
  if (!o.output.empty() || !o.outputs.empty() || !o.report.empty())
    throw InputError(
        "--verify-solution replays a solution and writes only --verify's report: leave out "
        "--output, --outputs and --report");
  checkOutputPath(o.verify);
  checkDriftTolerance(o.driftTolerance);
  const Table solution = readTable(o.verifySolution);
  o.track.initialGuess = "bounds";
  const auto prepared = prepareTrack(o.track);
  return verifyTrack(*prepared, solution, o.verifySolution, o);
}

int runTrack(TrackCommandOptions& o) {
  setQuiet(o.quiet);
  o.problem.inverse.progress = false;  // the inverse guess's own Ipopt log would interleave
  if (!o.verifySolution.empty()) {
    resolveTrackOptions(o);
    return verifyTrackSolution(o);
  }
  if (o.output.empty()) throw InputError("--output is required");
  checkOutputPath(o.output);
  if (!o.outputs.empty()) checkOutputPath(o.outputs);
  if (!o.report.empty()) checkOutputPath(o.report);
  if (!o.verify.empty()) {
    checkOutputPath(o.verify);
    checkDriftTolerance(o.driftTolerance);
  }
  resolveTrackOptions(o);
  const auto prepared = prepareTrack(o.track);
  const TrackCase& c = *prepared;
  for (const std::string& note : c.notes) progress("{}", note);
  const Transcription& tr = *c.problem.transcription;
  progress("{} on {} intervals ({} grid points): {} variables, {} constraints",
           toString(c.inverse->options.scheme), tr.getMesh().numIntervals,
           tr.getMesh().numGridPoints(), tr.numVariables(), tr.numConstraints());
  const SolveSolution s = solveTrack(c, !o.quiet);
  Table table = makeTrackSolutionTable(c, s);
  table.sourceFile = o.output;  // names it in the report
  writeTable(o.output, table);
  Table outputsTable;
  if (!o.outputs.empty() || !o.report.empty()) {
    outputsTable = makeTrackOutputsTable(c, s);
    outputsTable.sourceFile = o.outputs;
  }
  if (!o.outputs.empty()) writeTable(o.outputs, outputsTable);
  printSummary(c, s, o.output);
  if (!o.outputs.empty()) fmt::print("outputs: {}\n", o.outputs);
  // The page is written whatever the verdict, as `musco inverse --report` does.
  const auto writeReport = [&](int code) {
    if (!o.report.empty())
      writeSolveReport(o.report, table, s.result, &outputsTable, o.verify, o.runOptions);
    return code;
  };
  if (!s.result.success) {
    const std::string message =
        describeSolveFailure(s.result, {"--max-iterations", "--max-time"},
                             o.track.problem.maxIterations, o.track.problem.maxTime) +
        describeViolatedConstraints(tr, s.result.x, o.track.problem.constraintTolerance) +
        describeVariablesAtBounds(tr, s.result.x, kMusclesAtBoundsSuggestion);
    std::fprintf(stderr, "error: %s\n", message.c_str());
    return writeReport(kFailed);
  }
  if (!o.verify.empty()) return writeReport(verifyTrack(c, table, o.output, o));
  return writeReport(kSuccess);
}

void addTrackCommand(CLI::App& app) {
  auto o = std::make_shared<TrackCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "track",
      "Joint-kinematics tracking with real dynamics (MocoTrack's problem): coordinate values "
      "and speeds are states that track the reference, muscles and reserves drive them");
  addInverseProblemOptions(cmd, o->problem);
  // MocoTrack's names and defaults where they differ from MocoInverse's.
  cmd->remove_option(cmd->get_option("--kinematics"));
  cmd->add_option("--states-reference", o->problem.inverse.kinematics,
                  "Coordinates table to track (.mot/.sto; degrees converted)")
      ->required();
  cmd->remove_option(cmd->get_option("--initial-guess"));
  cmd->remove_option(cmd->get_option("--reserves-weight"));
  cmd->get_option("--tolerance")->default_val(1e-2);
  cmd->get_option("--constraint-tolerance")->default_val(1e-2);
  cmd->get_option("--minimize-activations")->description("Weight of an extra ∫Σa² dt cost term");
  cmd->add_flag("--remove-muscles", o->problem.inverse.removeAllMuscles,
                "Remove every muscle before reserves are added (Moco's ModOpRemoveMuscles)");
  cmd->add_option("--tracking-weight", o->track.trackingWeight,
                  "Global weight W of the state tracking (MocoTrack's "
                  "states_global_tracking_weight)")
      ->default_val(1.0);
  cmd->add_option("--weight", o->weights,
                  "Per-state weight STATE=W (/jointset/<joint>/<coord>/value or /speed, or a "
                  "coordinate's name for its value); repeatable or comma separated (a setup "
                  "file's array or [weight] table), default 1")
      ->delimiter(',');
  cmd->add_flag("--track-speeds", o->track.trackSpeeds,
                "Also track the speeds, as the reference's spline derivatives");
  cmd->add_option("--control-weight", o->track.controlWeight,
                  "Weight of the control effort ∫Σx² dt over every control")
      ->default_val(1e-3);
  cmd->add_option("--implicit-derivative-weight", o->track.implicitDerivativeWeight,
                  "Weight of ∫Σζ² dt over the compliant tendons' dF̃T/dt (MocoInverse's term, at "
                  "its ratio 0.01 to the effort weight; MocoTrack has none: 0 leaves the tendon "
                  "force rates free and the tendon states fail the forward replay)")
      ->default_val(1e-5);
  cmd->add_option("--dynamics", o->dynamics, "explicit or implicit multibody dynamics")
      ->default_val("explicit");
  cmd->add_option("--hessian", o->track.hessian,
                  "limited-memory (Moco's), exact (Simbody's terms by finite differences) or "
                  "exact-analytic (without them)")
      ->default_val("exact-analytic");
  cmd->add_option("--initial-guess", o->track.initialGuess,
                  "bounds, reference (the tracked states on the bounds guess), inverse (the "
                  "reference and `musco inverse`'s solution) or a solution file (.sto)")
      ->default_val("reference");
  cmd->add_option("--output", o->output,
                  "Solution table (.sto); required unless --verify-solution");
  cmd->add_option("--outputs", o->outputs,
                  "Table of derived quantities (.sto): muscle forces and fiber states, actuator "
                  "forces, tracking errors");
  CLI::Option* verify = cmd->add_option(
      "--verify", o->verify,
      "After solving, simulate the solution forward from its initial state with its controls "
      "and write the drift report (.json)");
  cmd->add_option("--drift-tolerance", o->driftTolerance,
                  "Largest drift of any state from the solution that passes (rad or m, rad/s or "
                  "m/s)")
      ->default_val(kDefaultDriftTolerance)
      ->needs(verify);
  addForwardOptions(cmd, o->forward, verify);
  addPlotsOption(cmd, o->plots, verify);
  cmd->add_option("--verify-solution", o->verifySolution,
                  "Solve nothing: replay this solution table (written earlier by musco track with "
                  "the same options) and write --verify's report")
      ->needs(verify);
  cmd->add_option("--report", o->report,
                  "Also write the HTML page of `musco report` (the solution, its outputs, Ipopt's "
                  "convergence and, with --verify, the forward replay)");
  cmd->add_flag("--quiet", o->quiet, "No progress messages");
  cmd->callback([o, cmd] {
    // The report's summary shows the run as a setup file (a solution file does not hold it).
    if (!o->report.empty()) o->runOptions = formatSetupFile(*cmd, o->report);
    setExitCode(runTrack(*o));
  });
}

}  // namespace

MUSCO_REGISTER_COMMAND(43, addTrackCommand);

}  // namespace musco::cli

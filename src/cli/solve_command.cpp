// `musco solve PROBLEM.toml`: a general optimal control problem on an OpenSim model (q and u as
// variables, explicit multibody dynamics), from a problem file (docs/solve.md). Thin: problem
// file → library (solve/) → solution table and summary.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <iterator>
#include <memory>

#include "cli/command_registry.hpp"
#include "cli/html_report_file.hpp"
#include "cli/solve_failure.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/atomic_file.hpp"
#include "io/table_writer.hpp"
#include "nlp/ipopt_solver.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_case.hpp"
#include "solve/solve_solution.hpp"

namespace musco::cli {
namespace {

struct SolveCommandOptions {
  std::string problem, output, report;
  std::vector<std::string> ipoptOptions;
  bool quiet = false;
};

int runSolve(const SolveCommandOptions& o) {
  setQuiet(o.quiet);
  ProblemFile file = readProblemFile(o.problem);
  if (!o.output.empty()) file.output = o.output;
  appendIpoptOptions(o.ipoptOptions, file.ipoptOptions);  // after the file's: the command line wins
  if (file.output.empty())
    throw InputError(o.problem, 0, "no output: give output.solution in the file or --output");
  checkOutputPath(file.output);
  if (!o.report.empty()) checkOutputPath(o.report);
  const auto prepared = prepareSolve(file);
  const SolveCase& c = *prepared;
  for (const std::string& note : c.notes) progress("{}", note);
  const Transcription& tr = *c.transcription;
  progress("{} on {} intervals ({} grid points): {} variables, {} constraints",
           toString(file.transcription.scheme), tr.getMesh().numIntervals,
           tr.getMesh().numGridPoints(), tr.numVariables(), tr.numConstraints());

  const SolveSolution s = solveCase(c, !o.quiet);
  Table table = makeSolveSolutionTable(c, s);
  table.sourceFile = file.output;  // names it in the report
  writeTable(file.output, table);

  const SolveResult& r = s.result;
  fmt::print("musco solve: model '{}', {} coordinates ({} states), {} controls\n",
             c.model->spec.name, c.model->coordinates.size(), c.ocp->numStates(),
             c.ocp->numControls());
  for (const std::string& note : c.notes) fmt::print("  {}\n", note);
  fmt::print("transcription: {}, {} intervals on [{:.6g}, {:.6g}] s{}\n",
             toString(file.transcription.scheme), tr.getMesh().numIntervals, s.times.front(),
             s.times.back(), c.ocp->hasFreeFinalTime() ? " (final time free)" : "");
  fmt::print("ipopt: {} ({}), {} iterations, objective {:.10g} (hessian {})\n", r.statusText,
             r.success ? "success" : "FAILED", r.iterations, r.objective, file.hessian);
  for (size_t i = 0; i < r.objectiveTerms.size(); ++i)
    fmt::print("  objective_{:<24} {:.10g}\n", c.costNames[i], r.objectiveTerms[i].second);
  fmt::print("final time: {:.10g} s\n", s.times.back());
  const auto& parameters = c.ocp->getVariables(VariableKind::Parameter);
  for (int j = 0; j < c.ocp->numParameters(); ++j)
    if (j != c.ocp->getFinalTimeParameter())
      fmt::print("parameter {}: {:.12g}\n", parameters[j].name,
                 s.trajectory(0, c.ocp->offsetOf(VariableKind::Parameter) + j));
  fmt::print("time: solve {:.3f} s ({:.2f} ms/iteration)\n", s.seconds,
             r.iterations ? 1e3 * r.solveTime / r.iterations : 0.0);
  fmt::print("output: {}\n", file.output);
  // The page is written whatever the verdict, as `musco inverse --report` does.
  if (!o.report.empty()) {
    std::ifstream problem(o.problem, std::ios::binary);  // the run's options, read once more
    writeSolveReport(o.report, table, r, nullptr, "",
                     std::string(std::istreambuf_iterator<char>(problem), {}));
  }
  if (!r.success) {
    const std::string message =
        describeSolveFailure(r, {"[solver] max-iterations", "[solver] max-time"},
                             file.maxIterations, file.maxTime) +
        describeViolatedConstraints(tr, r.x, file.constraintTolerance) +
        describeVariablesAtBounds(tr, r.x,
                                  "a bound held over much of the motion is often what the "
                                  "problem cannot get past: widen it in [bounds] (a control's "
                                  "bound is its actuator's strength), or free a fixed value");
    std::fprintf(stderr, "error: %s\n", message.c_str());
    return kFailed;
  }
  return kSuccess;
}

void addSolveCommand(CLI::App& app) {
  auto o = std::make_shared<SolveCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "solve",
      "A general optimal control problem on an OpenSim model (coordinate values and speeds as "
      "states, CoordinateActuators as controls), from a problem file (docs/solve.md)");
  cmd->add_option("problem", o->problem, "Problem file (.toml)")->required();
  cmd->add_option("--output", o->output, "Solution table (.sto); overrides output.solution");
  cmd->add_option("--report", o->report,
                  "Also write the HTML page of `musco report` (the solution and Ipopt's "
                  "convergence)");
  cmd->add_option("--ipopt-option", o->ipoptOptions,
                  "NAME=VALUE: set an Ipopt option after the problem file's [solver] "
                  "ipopt-option entries and musco's own settings, which it overrides "
                  "(repeatable or comma separated; docs/cli.md)")
      ->delimiter(',');
  cmd->add_flag("--quiet", o->quiet, "No progress messages");
  cmd->callback([o] { setExitCode(runSolve(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(42, addSolveCommand);

}  // namespace musco::cli

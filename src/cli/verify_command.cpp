// `musco verify`: check a `musco inverse` solution by forward integration of the muscle
// dynamics (CVODES explicit, IDAS implicit) under the same prescribed kinematics, and with
// --forward the full multibody forward simulation (coordinate drift). The problem
// is rebuilt from the same options (or setup file) the solution was computed with.
// With --problem PROBLEM.toml, the solution is a `musco solve` one instead: the whole model is
// integrated from its initial state with its controls (cli/solve_verification.hpp); the
// solution's header does not name its problem file, so the problem is given explicitly.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>

#include "cli/command_registry.hpp"
#include "cli/inverse_cli.hpp"
#include "cli/solve_verification.hpp"
#include "cli/verification.hpp"
#include "common/log.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/solution_tables.hpp"
#include "io/table_reader.hpp"

namespace musco::cli {
namespace {

struct VerifyCommandOptions {
  InverseProblemOptions problem;
  std::string solution, output, plots;
  std::string solveProblem;  ///< --problem: the solution is a `musco solve` one
  double driftTolerance = kDefaultDriftTolerance;
  ForwardCliOptions forward;
  bool quiet = false;
};

int runVerify(VerifyCommandOptions& o) {
  setQuiet(o.quiet);
  if (!o.solveProblem.empty())
    return runSolveVerification(o.solveProblem, o.solution, o.output, o.forward, o.plots,
                                o.driftTolerance);
  resolveInverseProblemOptions(o.problem);
  const auto inverseCase = prepareInverse(o.problem.inverse);
  const Table solution = readTable(o.solution);
  const Eigen::MatrixXd trajectory = readSolutionTrajectory(*inverseCase, solution);
  return runVerification(*inverseCase, trajectory, o.output, o.forward, o.plots);
}

void addVerifyCommand(CLI::App& app) {
  auto o = std::make_shared<VerifyCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Verify an inverse solution by forward integration (SUNDIALS CVODES and IDAS) of the "
      "muscle activation and tendon dynamics driven by its excitations, or (--problem) a "
      "`musco solve` solution by forward integration of the whole model");
  cmd->add_option("--solution", o->solution,
                  "Solution table written by `musco inverse` (or by `musco solve`, with --problem)")
      ->required();
  addInverseProblemOptions(cmd, o->problem,
                           "Solver options (read so that the inverse's setup file can be reused; "
                           "verify solves nothing)");
  // Required for an inverse solution only: prepareInverse says so (exit 2) when they are missing.
  CLI::Option* model = cmd->get_option("--model")->required(false)->description(
      "OpenSim model (.osim); required for an inverse solution");
  CLI::Option* kinematics = cmd->get_option("--kinematics")
                                ->required(false)
                                ->description(
                                    "Coordinates table (.mot/.sto); required for an inverse "
                                    "solution");
  cmd->add_option(
         "--problem", o->solveProblem,
         "Problem file (.toml) of a `musco solve` solution: integrate the whole model from "
         "the solution's initial state with its controls and report each state's drift "
         "from the solution (instead of the inverse options)")
      ->excludes(model)
      ->excludes(kinematics);
  cmd->add_option("--drift-tolerance", o->driftTolerance,
                  "With --problem: the largest drift of any state from the solution that passes "
                  "(rad or m, rad/s or m/s)")
      ->default_val(kDefaultDriftTolerance);
  cmd->add_option("--output", o->output, "Verification report (.json)")->required();
  addForwardOptions(cmd, o->forward);
  addPlotsOption(cmd, o->plots);
  cmd->add_flag("--quiet", o->quiet, "No progress messages");
  cmd->callback([o] { setExitCode(runVerify(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(50, addVerifyCommand);

}  // namespace musco::cli

// `musco verify`: check a `musco inverse` solution by forward integration of the muscle
// dynamics (CVODES explicit, IDAS implicit) under the same prescribed kinematics, and with
// --forward the full multibody forward simulation (coordinate drift). The problem
// is rebuilt from the same options (or setup file) the solution was computed with.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>

#include "cli/command_registry.hpp"
#include "cli/inverse_cli.hpp"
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
  ForwardCliOptions forward;
  bool quiet = false;
};

int runVerify(VerifyCommandOptions& o) {
  setQuiet(o.quiet);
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
      "muscle activation and tendon dynamics driven by its excitations");
  cmd->add_option("--solution", o->solution, "Solution table written by `musco inverse`")
      ->required();
  addInverseProblemOptions(cmd, o->problem);
  cmd->add_option("--output", o->output, "Verification report (.json)")->required();
  addForwardOptions(cmd, o->forward);
  addPlotsOption(cmd, o->plots);
  cmd->add_flag("--quiet", o->quiet, "No progress messages");
  cmd->callback([o] { setExitCode(runVerify(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(50, addVerifyCommand);

}  // namespace musco::cli

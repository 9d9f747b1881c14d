// `musco static-optimization`: OpenSim's Static Optimization (opensim-algorithms.md §5; the
// library call is static_optimization/static_optimization.hpp): per kinematics frame, min Σ|x|^p
// over the muscle activations and actuator controls subject to the equations of motion of every
// unconstrained coordinate. Writes PREFIX_activation.sto and PREFIX_force.sto with OpenSim's
// column names and prints the worst moment-balance residual. --solver exact (default) solves
// each frame exactly; --solver opensim-ipopt runs OpenSim's own early-stopped optimizer.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>
#include <optional>

#include "cli/command_registry.hpp"
#include "cli/coordinates_options.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/external_loads.hpp"
#include "io/function_based_paths.hpp"
#include "io/model_edits.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "model/applied_loads.hpp"
#include "model/joint_welds.hpp"
#include "model/simbody_model.hpp"
#include "nlp/solver_heap.hpp"
#include "static_optimization/frame_kinematics.hpp"
#include "static_optimization/static_optimization.hpp"

namespace musco::cli {
namespace {

struct SoOptions {
  std::string model, functionBasedPaths, kinematics, externalLoads, actuators, outputPrefix,
      physiology = "on", solver = "exact";
  std::vector<std::string> weld;
  double filter = -1.0, exponent = 2.0, convergenceTolerance = 1e-4;
  std::optional<double> t0, t1, reserves, reserveBound;
  std::optional<double> maxTime;
  int stepInterval = 1, threads = 0, maxIterations = 100;
  bool allowExtraColumns = false, quiet = false, reservesAllCoordinates = false;
};

int runStaticOptimization(const SoOptions& o) {
  setQuiet(o.quiet);
  prepareSolverHeap();  // before the model load too, as musco inverse does
  if (o.filter <= 0 && o.filter != -1.0)
    throw InputError(fmt::format(
        "--filter {}: expected a cut-off frequency > 0 Hz (or -1 for no filter)", o.filter));
  if (!(o.exponent > 1.0))
    throw InputError(fmt::format("--exponent {}: expected a number > 1", o.exponent));
  if (o.physiology != "on" && o.physiology != "off")
    throw InputError(fmt::format("--physiology {}: expected on or off", o.physiology));
  if (o.solver != "exact" && o.solver != "opensim-ipopt")
    throw InputError(fmt::format("--solver {}: expected exact or opensim-ipopt", o.solver));
  if (!(o.convergenceTolerance > 0))
    throw InputError(
        fmt::format("--convergence-tolerance {}: expected a number > 0", o.convergenceTolerance));
  if (o.maxIterations < 1)
    throw InputError(fmt::format("--max-iterations {}: expected an integer ≥ 1", o.maxIterations));
  if (o.stepInterval < 1)
    throw InputError(fmt::format("--step-interval {}: expected an integer ≥ 1", o.stepInterval));
  if (o.maxTime && !(*o.maxTime > 0 && *o.maxTime <= 1e9))
    throw InputError(
        fmt::format("--max-time {}: expected a number of seconds in (0, 1e9]", *o.maxTime));
  if (o.reserveBound && !o.reserves)
    throw InputError("--reserve-bound needs --reserves OPTIMAL_FORCE");
  const auto start = std::chrono::steady_clock::now();

  ModelSpec spec = readOsim(o.model);
  if (!o.functionBasedPaths.empty()) applyFunctionBasedPathSet(o.functionBasedPaths, spec);
  // Actuators before welds: the weld then drops (with a warning) a file's reserves on the
  // coordinates it removes, instead of those reserves naming a coordinate that is gone.
  if (!o.actuators.empty()) appendActuators(spec, o.actuators);
  if (!o.weld.empty()) weldJoints(spec, o.weld);
  if (o.reserves)
    progress("{}", describeReserves(addReserveActuators(spec, *o.reserves, o.reserveBound,
                                                        o.reservesAllCoordinates
                                                            ? ReserveRule::AllCoordinates
                                                            : ReserveRule::SkipActuatedCoordinates),
                                    *o.reserves));
  for (const std::string& s : spec.skipped) warning("{}: not modelled: {}", o.model, s);
  const SimbodyModel model(spec);
  SoKinematicsOptions kinOptions;
  kinOptions.lowpassCutoffHz = o.filter;
  kinOptions.allowExtraColumns = o.allowExtraColumns;
  const StaticOptimizationKinematics kinematics(readTable(o.kinematics), spec, kinOptions);
  std::unique_ptr<AppliedLoads> loads;
  if (!o.externalLoads.empty())
    loads = std::make_unique<AppliedLoads>(readExternalLoads(o.externalLoads), spec);
  const double t0 = o.t0.value_or(kinematics.rowTimes().front());
  const double t1 = o.t1.value_or(kinematics.rowTimes().back());
  const std::vector<int> rows = kinematics.selectFrames(t0, t1, o.stepInterval);

  StaticOptimizationOptions options;
  options.exponent = o.exponent;
  options.useMusclePhysiology = o.physiology == "on";
  options.threads = o.threads;
  options.solver = o.solver == "opensim-ipopt" ? StaticOptimizationSolver::OpenSimIpopt
                                               : StaticOptimizationSolver::Exact;
  options.convergenceTolerance = o.convergenceTolerance;
  options.maxIterations = o.maxIterations;
  options.maxTime = o.maxTime.value_or(0.0);
  progress("static optimization: {} frames, {} muscles, {} actuators", rows.size(),
           spec.muscles.size(), spec.actuators.size());
  const StaticOptimizationResult r =
      solveStaticOptimization(model, kinematics, loads.get(), rows, options);

  const std::string activationPath = o.outputPrefix + "_activation.sto";
  const std::string forcePath = o.outputPrefix + "_force.sto";
  writeTable(activationPath, activationTable(r));
  writeTable(forcePath, forceTable(r));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  int unconverged = 0, unbalanced = 0, stoppedShort = 0, timedOut = 0;
  std::string stopped;  // frames where the solver stopped short but x balances, and why
  for (std::size_t f = 0; f < r.times.size(); ++f) {
    if (r.timedOut[f]) {
      ++timedOut;
      continue;
    }
    unconverged += !r.converged[f];
    unbalanced += !r.balanced[f];
    if (r.converged[f] || !r.balanced[f]) continue;
    ++stoppedShort;
    stopped +=
        fmt::format("{}{:.8g} s ({})", stopped.empty() ? "" : ", ", r.times[f], r.solverStatus[f]);
  }
  Eigen::Index frame = 0, coord = 0;
  // Frames left unsolved by --max-time hold NaN: the worst residual is over the solved ones.
  const Eigen::MatrixXd solvedResiduals = r.residuals.array().isNaN().select(0.0, r.residuals);
  const double worst =
      solvedResiduals.size() ? solvedResiduals.cwiseAbs().maxCoeff(&frame, &coord) : 0.0;
  fmt::print("static optimization of model '{}': {} muscles, {} actuators, {} coordinates\n",
             spec.name, r.numMuscles, r.controlNames.size() - r.numMuscles,
             r.coordinateNames.size());
  fmt::print(
      "frames:    {} from {:.8g} to {:.8g} s (step interval {}){}\n", r.times.size(),
      r.times.front(), r.times.back(), o.stepInterval,
      o.filter > 0 ? fmt::format(", coordinates low-pass filtered at {:g} Hz", o.filter) : "");
  fmt::print("problem:   min Σ|x|^{:g}, physiology {}{}\n", o.exponent, o.physiology,
             loads ? fmt::format(", {} external force(s)", loads->numForces()) : "");
  if (r.residuals.size())
    fmt::print("balance:   worst |moment-balance residual| {:.3g} (N·m or N) at {} {:.4f} s\n",
               worst, r.coordinateNames[coord], r.times[frame]);
  fmt::print("solver:    {}: {} of {} frames converged; {:.3f} ms per frame ({} threads)\n",
             o.solver == "exact" ? "exact"
                                 : fmt::format("opensim-ipopt (tolerance {:g}, at most {} "
                                               "iterations)",
                                               o.convergenceTolerance, o.maxIterations),
             r.times.size() - unconverged - timedOut, r.times.size(),
             1e3 * r.seconds / r.times.size(), r.threads);
  fmt::print("time:      {:.3f} s\n", seconds);
  fmt::print("output:    {}\n           {}\n", activationPath, forcePath);
  if (!stopped.empty())
    warning(
        "{} frame(s) where the optimizer stopped without converging but its last iterate meets "
        "the equations of motion (recorded, as OpenSim does): {}",
        stoppedShort, stopped);
  if (timedOut > 0) {
    std::fprintf(stderr,
                 "error: the wall-clock time limit of %g s (--max-time) was reached: %d of %zu "
                 "frames were not solved (written as NaN rows); raise the limit or use fewer "
                 "frames (--step-interval)\n",
                 *o.maxTime, timedOut, r.times.size());
    return kFailed;
  }
  if (unbalanced > 0) {
    warning(
        "{} frame(s) could not meet the equations of motion within the control bounds "
        "(last iterate recorded, as OpenSim does); add reserves (--reserves)",
        unbalanced);
    return kFailed;
  }
  return kSuccess;
}

void addStaticOptimizationCommand(CLI::App& app) {
  auto o = std::make_shared<SoOptions>();
  CLI::App* c = app.add_subcommand(
      "static-optimization",
      "OpenSim Static Optimization: per-frame muscle activations minimising Σ|a|^p");
  c->add_option("--model", o->model, "OpenSim model (.osim)")->required();
  addFunctionBasedPathsOption(c, o->functionBasedPaths);
  c->add_option("--kinematics", o->kinematics, "Coordinates table (.mot/.sto)")->required();
  c->add_option("--external-loads", o->externalLoads, "ExternalLoads file (.xml)");
  c->add_option("--actuators", o->actuators,
                "ForceSet file (.xml) appended to the model (names it already has are skipped, "
                "as OpenSim does)");
  c->add_option("--t0", o->t0, "Start time (s; first frame = last row at or before it)");
  c->add_option("--t1", o->t1, "End time (s; last frame = last row at or before it)");
  c->add_option("--step-interval", o->stepInterval,
                "OpenSim's step_interval: besides the first and last, only rows whose index is "
                "a multiple of it")
      ->default_val(1);
  c->add_option("--filter", o->filter,
                "Low-pass cut-off (Hz) applied to the whole coordinates table; -1: none")
      ->default_val(-1.0);
  c->add_option("--weld", o->weld, "Joints to replace by welds (repeatable)");
  c->add_option("--reserves", o->reserves,
                "Add a CoordinateActuator of this optimal force to every unconstrained "
                "coordinate that has none yet (Moco's ModOpAddReserves)");
  c->add_flag("--reserves-all-coordinates", o->reservesAllCoordinates,
              "With --reserves: also on coordinates that already have a CoordinateActuator");
  c->add_option("--reserve-bound", o->reserveBound, "Bound on the reserves' controls");
  c->add_flag("--allow-extra-columns", o->allowExtraColumns,
              "Ignore table columns that match no coordinate");
  c->add_option("--exponent", o->exponent, "Activation exponent p (> 1)")->default_val(2.0);
  c->add_option("--physiology", o->physiology,
                "on: F̂ = rigid-tendon active force at a = 1; off: F̂ = max isometric force")
      ->default_val("on");
  c->add_option("--solver", o->solver,
                "exact (default): the true optimum of each frame (to 1e-10), ~0.3 ms per frame, "
                "independent of solver settings. opensim-ipopt: OpenSim's own optimizer "
                "(SimTK::Optimizer InteriorPoint, tolerance 1e-4, L-BFGS, start x = 0), which "
                "stops short of the optimum as OpenSim does: reproduces most of OpenSim's "
                "frames, ~10 ms per frame, solves one at a time")
      ->default_val("exact");
  c->add_option("--convergence-tolerance", o->convergenceTolerance,
                "opensim-ipopt: OpenSim's optimizer_convergence_criterion")
      ->default_val(1e-4);
  c->add_option("--max-iterations", o->maxIterations,
                "opensim-ipopt: OpenSim's optimizer_max_iterations")
      ->default_val(100);
  c->add_option("--max-time", o->maxTime,
                "Wall-clock limit (s), checked before each frame: frames not started by then "
                "are written as NaN rows and the exit code is 1 [none]");
  c->add_option("--threads", o->threads,
                "Worker threads (default 0: one per hardware thread; results are the same bit "
                "for bit for any count)");
  c->add_option("--output-prefix", o->outputPrefix,
                "Writes PREFIX_activation.sto and PREFIX_force.sto")
      ->required();
  c->add_flag("--quiet", o->quiet, "No progress messages");
  c->callback([o] { setExitCode(runStaticOptimization(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(45, addStaticOptimizationCommand);

}  // namespace musco::cli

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
#include "io/function_based_paths.hpp"
#include "io/model_edits.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "model/joint_welds.hpp"
#include "nlp/solver_heap.hpp"
#include "static_optimization/static_optimization.hpp"
#include "static_optimization/static_optimization_run.hpp"

namespace musco::cli {
namespace {

struct SoOptions {
  StaticOptimizationRunOptions run;  ///< what Python's musco.static_optimization takes too
  std::string model, functionBasedPaths, kinematics, actuators, outputPrefix, physiology = "on";
  std::vector<std::string> weld;
  std::optional<double> reserves, reserveBound;
  bool quiet = false, reservesAllCoordinates = false;
};

int runStaticOptimizationCommand(const SoOptions& o) {
  setQuiet(o.quiet);
  prepareSolverHeap();  // before the model load too, as musco inverse does
  if (o.physiology != "on" && o.physiology != "off")
    throw InputError(fmt::format("--physiology {}: expected on or off", o.physiology));
  StaticOptimizationRunOptions run = o.run;
  run.physiology = o.physiology == "on";
  checkStaticOptimizationRunOptions(run);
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
  warnNotModelled(spec);
  const StaticOptimizationResult r = runStaticOptimization(spec, readTable(o.kinematics), run);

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
      r.times.front(), r.times.back(), run.stepInterval,
      run.filter > 0 ? fmt::format(", coordinates low-pass filtered at {:g} Hz", run.filter) : "");
  fmt::print("problem:   min Σ|x|^{:g}, physiology {}{}\n", run.exponent, o.physiology,
             r.numExternalForces ? fmt::format(", {} external force(s)", r.numExternalForces) : "");
  if (r.residuals.size())
    fmt::print("balance:   worst |moment-balance residual| {:.3g} (N·m or N) at {} {:.4f} s\n",
               worst, r.coordinateNames[coord], r.times[frame]);
  fmt::print("solver:    {}: {} of {} frames converged; {:.3f} ms per frame ({} threads)\n",
             run.solver == "exact" ? "exact"
                                   : fmt::format("opensim-ipopt (tolerance {:g}, at most {} "
                                                 "iterations)",
                                                 run.convergenceTolerance, run.maxIterations),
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
                 *run.maxTime, timedOut, r.times.size());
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
  c->add_option("--external-loads", o->run.externalLoads, "ExternalLoads file (.xml)");
  c->add_option("--actuators", o->actuators,
                "ForceSet file (.xml) appended to the model (names it already has are skipped, "
                "as OpenSim does)");
  c->add_option("--t0", o->run.t0, "Start time (s; first frame = last row at or before it)");
  c->add_option("--t1", o->run.t1, "End time (s; last frame = last row at or before it)");
  c->add_option("--step-interval", o->run.stepInterval,
                "OpenSim's step_interval: besides the first and last, only rows whose index is "
                "a multiple of it")
      ->default_val(1);
  c->add_option("--filter", o->run.filter,
                "Low-pass cut-off (Hz) applied to the whole coordinates table; -1: none")
      ->default_val(-1.0);
  c->add_option("--weld", o->weld, "Joints to replace by welds (repeatable or comma separated)")
      ->delimiter(',');
  c->add_option("--reserves", o->reserves,
                "Add a CoordinateActuator of this optimal force to every unconstrained "
                "coordinate that has none yet (Moco's ModOpAddReserves)");
  c->add_flag("--reserves-all-coordinates", o->reservesAllCoordinates,
              "With --reserves: also on coordinates that already have a CoordinateActuator");
  c->add_option("--reserve-bound", o->reserveBound, "Bound on the reserves' controls");
  c->add_flag("--allow-extra-columns", o->run.allowExtraColumns,
              "Ignore table columns that match no coordinate");
  c->add_option("--exponent", o->run.exponent, "Activation exponent p (> 1)")->default_val(2.0);
  c->add_option("--physiology", o->physiology,
                "on: F̂ = rigid-tendon active force at a = 1; off: F̂ = max isometric force")
      ->default_val("on");
  c->add_option("--solver", o->run.solver,
                "exact (default): the true optimum of each frame (to 1e-10), ~0.3 ms per frame, "
                "independent of solver settings. opensim-ipopt: OpenSim's own optimizer "
                "(SimTK::Optimizer InteriorPoint, tolerance 1e-4, L-BFGS, start x = 0), which "
                "stops short of the optimum as OpenSim does: reproduces most of OpenSim's "
                "frames, ~10 ms per frame, solves one at a time")
      ->default_val("exact");
  c->add_option("--convergence-tolerance", o->run.convergenceTolerance,
                "opensim-ipopt: OpenSim's optimizer_convergence_criterion")
      ->default_val(1e-4);
  c->add_option("--max-iterations", o->run.maxIterations,
                "opensim-ipopt: OpenSim's optimizer_max_iterations")
      ->default_val(100);
  c->add_option("--max-time", o->run.maxTime,
                "Wall-clock limit (s), checked before each frame: frames not started by then "
                "are written as NaN rows and the exit code is 1 [none]");
  c->add_option("--threads", o->run.threads,
                "Worker threads (default 0: one per hardware thread; results are the same bit "
                "for bit for any count)");
  c->add_option("--output-prefix", o->outputPrefix,
                "Writes PREFIX_activation.sto and PREFIX_force.sto")
      ->required();
  c->add_flag("--quiet", o->quiet, "No progress messages");
  c->callback([o] { setExitCode(runStaticOptimizationCommand(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(45, addStaticOptimizationCommand);

}  // namespace musco::cli

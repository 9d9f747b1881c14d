#include "static_optimization/static_optimization_run.hpp"

#include <fmt/format.h>

#include <memory>

#include "common/error.hpp"
#include "common/log.hpp"
#include "io/external_loads.hpp"
#include "model/applied_loads.hpp"
#include "model/simbody_model.hpp"
#include "nlp/solver_heap.hpp"
#include "static_optimization/frame_kinematics.hpp"

namespace musco {

void checkStaticOptimizationRunOptions(const StaticOptimizationRunOptions& o) {
  if (o.filter <= 0 && o.filter != -1.0)
    throw InputError(fmt::format(
        "--filter {}: expected a cut-off frequency > 0 Hz (or -1 for no filter)", o.filter));
  if (!(o.exponent > 1.0))
    throw InputError(fmt::format("--exponent {}: expected a number > 1", o.exponent));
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
}

StaticOptimizationResult runStaticOptimization(const ModelSpec& spec, const Table& coordinates,
                                               const StaticOptimizationRunOptions& o) {
  checkStaticOptimizationRunOptions(o);
  prepareSolverHeap();
  const SimbodyModel model(spec);
  SoKinematicsOptions kinOptions;
  kinOptions.lowpassCutoffHz = o.filter;
  kinOptions.allowExtraColumns = o.allowExtraColumns;
  const StaticOptimizationKinematics kinematics(coordinates, spec, kinOptions);
  std::unique_ptr<AppliedLoads> loads;
  if (!o.externalLoads.empty())
    loads = std::make_unique<AppliedLoads>(readExternalLoads(o.externalLoads), spec);
  const std::vector<int> rows =
      kinematics.selectFrames(o.t0.value_or(kinematics.rowTimes().front()),
                              o.t1.value_or(kinematics.rowTimes().back()), o.stepInterval);
  StaticOptimizationOptions options;
  options.exponent = o.exponent;
  options.useMusclePhysiology = o.physiology;
  options.threads = o.threads;
  options.solver = o.solver == "opensim-ipopt" ? StaticOptimizationSolver::OpenSimIpopt
                                               : StaticOptimizationSolver::Exact;
  options.convergenceTolerance = o.convergenceTolerance;
  options.maxIterations = o.maxIterations;
  options.maxTime = o.maxTime.value_or(0.0);
  progress("static optimization: {} frames, {} muscles, {} actuators", rows.size(),
           spec.muscles.size(), spec.actuators.size());
  StaticOptimizationResult r =
      solveStaticOptimization(model, kinematics, loads.get(), rows, options);
  r.numExternalForces = loads ? loads->numForces() : 0;
  return r;
}

}  // namespace musco

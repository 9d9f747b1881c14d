// musco.static_optimization: OpenSim's Static Optimization per frame (`musco
// static-optimization`, static_optimization/static_optimization.hpp) on a loaded model, the
// GIL released. The option checks and their messages are the command line's.
#include "static_optimization/static_optimization.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.hpp"
#include "common/error.hpp"
#include "io/external_loads.hpp"
#include "loaded_model.hpp"
#include "model/applied_loads.hpp"
#include "model/simbody_model.hpp"
#include "nlp/solver_heap.hpp"
#include "static_optimization/frame_kinematics.hpp"
#include "table_conversion.hpp"

namespace py = pybind11;

namespace musco::python {
namespace {

struct SoArguments {
  std::string externalLoads, solver = "exact";
  double filter = -1.0, exponent = 2.0, convergenceTolerance = 1e-4;
  std::optional<double> t0, t1, maxTime;
  int stepInterval = 1, threads = 0, maxIterations = 100;
  bool physiology = true, allowExtraColumns = false;
};

void check(const SoArguments& o) {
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

StaticOptimizationResult solve(const ModelSpec& spec, const Table& coordinates,
                               const SoArguments& o) {
  check(o);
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
  return solveStaticOptimization(model, kinematics, loads.get(), rows, options);
}

}  // namespace

void bindStaticOptimization(py::module_& m) {
  m.def(
      "static_optimization",
      [](const std::shared_ptr<LoadedModel>& model, const py::dict& coordinates,
         const std::string& externalLoads, double filter, std::optional<double> t0,
         std::optional<double> t1, int stepInterval, double exponent, bool physiology,
         const std::string& solver, double convergenceTolerance, int maxIterations, int threads,
         std::optional<double> maxTime, bool allowExtraColumns) {
        SoArguments o;
        o.externalLoads = externalLoads;
        o.filter = filter;
        o.t0 = t0;
        o.t1 = t1;
        o.stepInterval = stepInterval;
        o.exponent = exponent;
        o.physiology = physiology;
        o.solver = solver;
        o.convergenceTolerance = convergenceTolerance;
        o.maxIterations = maxIterations;
        o.threads = threads;
        o.maxTime = maxTime;
        o.allowExtraColumns = allowExtraColumns;
        const Table table = tableFromDict(coordinates);
        StaticOptimizationResult r;
        Table activations, forces;
        {
          py::gil_scoped_release release;
          r = solve(model->spec, table, o);
          activations = activationTable(r);
          forces = forceTable(r);
        }
        py::dict d;
        d["activations"] = tableToDict(activations);
        d["forces"] = tableToDict(forces);
        d["times"] = r.times;
        d["coordinates"] = r.coordinateNames;
        d["residuals"] = r.residuals;
        d["net_forces"] = r.netForces;
        d["iterations"] = r.iterations;
        d["converged"] = std::vector<bool>(r.converged.begin(), r.converged.end());
        d["balanced"] = std::vector<bool>(r.balanced.begin(), r.balanced.end());
        d["solver_status"] = r.solverStatus;
        d["seconds"] = r.seconds;
        return d;
      },
      py::arg("model"), py::arg("coordinates"), py::arg("external_loads") = "",
      py::arg("filter") = -1.0, py::arg("t0") = py::none(), py::arg("t1") = py::none(),
      py::arg("step_interval") = 1, py::arg("exponent") = 2.0, py::arg("physiology") = true,
      py::arg("solver") = "exact", py::arg("convergence_tolerance") = 1e-4,
      py::arg("max_iterations") = 100, py::arg("threads") = 0, py::arg("max_time") = py::none(),
      py::arg("allow_extra_columns") = false,
      "musco static-optimization on a loaded model (table dicts and per-frame figures out).");
}

}  // namespace musco::python

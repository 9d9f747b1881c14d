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
#include "loaded_model.hpp"
#include "static_optimization/static_optimization_run.hpp"
#include "table_conversion.hpp"

namespace py = pybind11;

namespace musco::python {

void bindStaticOptimization(py::module_& m) {
  m.def(
      "static_optimization",
      [](const std::shared_ptr<LoadedModel>& model, const py::dict& coordinates,
         const std::string& externalLoads, double filter, std::optional<double> t0,
         std::optional<double> t1, int stepInterval, double exponent, bool physiology,
         const std::string& solver, double convergenceTolerance, int maxIterations, int threads,
         std::optional<double> maxTime, bool allowExtraColumns) {
        StaticOptimizationRunOptions o;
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
          r = runStaticOptimization(model->spec, table, o);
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

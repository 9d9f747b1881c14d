// musco.inverse: `musco inverse` as two calls, prepare_inverse (load, edit, precompute) and
// solve_inverse (Ipopt), both with the GIL released so that trials in a thread pool run in
// parallel. Options arrive as the command line's long names with '_' for '-', and are checked
// by the command line's own code (cli/inverse_cli.cpp), so messages and defaults are the same.
// Progress: python_progress.hpp (the Python callback and Ctrl-C after every Ipopt iteration).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "cli/inverse_cli.hpp"
#include "cli/solve_failure.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/solution_tables.hpp"
#include "prepared_case.hpp"
#include "python_options.hpp"
#include "python_progress.hpp"
#include "table_conversion.hpp"

namespace py = pybind11;

namespace musco::python {

cli::InverseProblemOptions inverseOptionsFrom(const py::dict& d) {
  cli::InverseProblemOptions o;
  InverseOptions& in = o.inverse;
  take(d, "model", in.model);
  take(d, "kinematics", in.kinematics);
  take(d, "external_loads", in.externalLoads);
  take(d, "actuators", in.actuators);
  take(d, "function_based_paths", in.functionBasedPaths);
  take(d, "remove_muscles", in.removedMuscles);
  take(d, "t0", in.t0);
  take(d, "t1", in.t1);
  take(d, "mesh_interval", in.meshInterval);
  take(d, "transcription", o.transcription);
  take(d, "filter", in.filterHz);
  take(d, "allow_extra_columns", in.allowExtraColumns);
  take(d, "weld", o.weld);
  take(d, "tendon", o.tendon);
  take(d, "ignore_passive", in.ignorePassive);
  take(d, "active_width_scale", in.activeWidthScale);
  take(d, "fiber_damping", in.fiberDamping);
  take(d, "reserves", in.reserves);
  take(d, "reserves_all_coordinates", in.reservesAllCoordinates);
  take(d, "reserve_bound", in.reserveBound);
  take(d, "reserves_weight", in.reservesWeight);
  take(d, "minimize_activations", in.minimizeActivations);
  take(d, "tolerance", in.tolerance);
  take(d, "constraint_tolerance", in.constraintTolerance);
  take(d, "max_iterations", in.maxIterations);
  take(d, "max_time", o.maxTime);
  take(d, "objective_scaling", in.objectiveScaling);
  take(d, "ipopt_option", in.ipoptOptions);
  take(d, "initial_guess", in.initialGuess);
  take(d, "emg", in.emg.file);
  take(d, "emg_map", in.emg.map);
  take(d, "emg_mode", o.emgMode);
  take(d, "emg_weight", in.emg.weight);
  take(d, "emg_band", in.emg.band);
  take(d, "emg_scale_bounds", o.emgScaleBounds);
  take(d, "emg_filter", in.emg.filterHz);
  in.progress = false;  // progress goes to the Python callback instead of stderr
  return o;
}

namespace {

struct InverseRun {
  std::shared_ptr<PreparedCase> prepared;
  InverseSolution solution;
  const InverseCase& c() const { return *prepared->c; }
};

py::dict resultToDict(const SolveResult& r) {
  py::dict d;
  d["status"] = toString(r.status);
  d["status_text"] = r.statusText;
  d["success"] = r.success;
  d["iterations"] = r.iterations;
  d["objective"] = r.objective;
  d["objective_terms"] = r.objectiveTerms;
  d["objective_scaling"] = r.objectiveScaling;
  d["primal_infeasibility"] = r.primalInfeasibility;
  d["dual_infeasibility"] = r.dualInfeasibility;
  d["solve_time"] = r.solveTime;
  return d;
}

std::string failureMessage(const InverseRun& run) {
  const InverseCase& c = run.c();
  const SolveResult& r = run.solution.result;
  const Transcription& tr = *c.transcription;
  std::string message = cli::describeSolveFailure(r, {"max_iterations=", "max_time="},
                                                  c.options.maxIterations, c.options.maxTime);
  message += cli::describeViolatedConstraints(tr, tr.packTrajectory(run.solution.trajectory),
                                              c.options.constraintTolerance);
  return message;
}

}  // namespace

void bindInverse(py::module_& m) {
  py::class_<PreparedCase, std::shared_ptr<PreparedCase>>(
      m, "InverseCase", "A loaded and precomputed inverse problem (inverse_pipeline.hpp).")
      .def_property_readonly("notes", [](const PreparedCase& p) { return p.c->notes; })
      .def_property_readonly("t0", [](const PreparedCase& p) { return p.c->t0; })
      .def_property_readonly("t1", [](const PreparedCase& p) { return p.c->t1; })
      .def_property_readonly(
          "num_variables", [](const PreparedCase& p) { return p.c->transcription->numVariables(); })
      .def_property_readonly(
          "num_constraints",
          [](const PreparedCase& p) { return p.c->transcription->numConstraints(); })
      .def_property_readonly("load_seconds", [](const PreparedCase& p) { return p.c->loadSeconds; })
      .def_property_readonly("precompute_seconds",
                             [](const PreparedCase& p) { return p.c->precomputeSeconds; });

  py::class_<InverseRun, std::shared_ptr<InverseRun>>(m, "InverseRun", "A solved inverse problem.")
      .def_property_readonly("result",
                             [](const InverseRun& r) { return resultToDict(r.solution.result); })
      .def_property_readonly("solve_seconds",
                             [](const InverseRun& r) { return r.solution.solveSeconds; })
      .def_property_readonly("case", [](const InverseRun& r) { return r.prepared; })
      .def("solution_table",
           [](const InverseRun& r) { return tableToDict(makeSolutionTable(r.c(), r.solution)); })
      .def("outputs_table",
           [](const InverseRun& r) { return tableToDict(makeOutputsTable(r.c(), r.solution)); })
      .def("force_balance_residuals",
           [](const InverseRun& r) {
             return calcForceBalanceResiduals(r.c(), r.solution.trajectory);
           })
      .def("failure_message", &failureMessage);

  m.def(
      "prepare_inverse",
      [](const py::dict& options) {
        cli::InverseProblemOptions o = inverseOptionsFrom(options);
        auto prepared = std::make_shared<PreparedCase>();
        py::gil_scoped_release release;
        cli::resolveInverseProblemOptions(o);
        prepared->c = prepareInverse(o.inverse);
        return prepared;
      },
      py::arg("options"),
      "Loads, edits and precomputes an inverse problem from the command line's options "
      "(names with '_' for '-'). Raises musco.InputError on bad input.");

  m.def(
      "solve_inverse",
      [](const std::shared_ptr<PreparedCase>& prepared, const py::object& callback) {
        auto run = std::make_shared<InverseRun>();
        run->prepared = prepared;
        PythonProgress progress(callback);
        const IterationCallback onIteration = progress.callback();
        {
          py::gil_scoped_release release;
          run->solution = solveInverse(*prepared->c, onIteration);
        }
        progress.rethrowIfStopped();
        return run;
      },
      py::arg("case"), py::arg("callback") = py::none(),
      "Solves a prepared inverse problem with Ipopt, the GIL released. `callback(info)` is "
      "called after every iteration with a dict (iteration, objective, primal_infeasibility, "
      "dual_infeasibility, barrier_parameter, restoration); an exception it raises, or a "
      "KeyboardInterrupt, stops the solve and is raised here. A failed solve is not an "
      "exception: see result['success'].");
}

}  // namespace musco::python

// musco.track: `musco track` (track/track_case.hpp), the GIL released, progress and Ctrl-C as
// for inverse (python_progress.hpp). Options: the inverse's (python_options.hpp) with the
// states reference as `kinematics`, and the track command's own keys; `verify`,
// `drift_tolerance` and `track_gains` run `musco track --verify`'s forward check.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "bindings.hpp"
#include "cli/solve_failure.hpp"
#include "cli/solve_verification.hpp"
#include "cli/track_forward_problem.hpp"
#include "common/error.hpp"
#include "drift_report.hpp"
#include "python_options.hpp"
#include "python_progress.hpp"
#include "table_conversion.hpp"
#include "track/track_case.hpp"

namespace py = pybind11;

namespace musco::python {

void bindTrack(py::module_& m) {
  m.def(
      "track_problem",
      [](const py::dict& d, const py::object& callback) {
        cli::InverseProblemOptions io = inverseOptionsFrom(d);
        TrackOptions t;
        io.inverse.initialGuess = "bounds";  // the inverse's guess keys are not track's
        take(d, "initial_guess", t.initialGuess);
        take(d, "remove_all_muscles", io.inverse.removeAllMuscles);
        take(d, "tracking_weight", t.trackingWeight);
        take(d, "track_speeds", t.trackSpeeds);
        take(d, "control_weight", t.controlWeight);
        take(d, "implicit_derivative_weight", t.implicitDerivativeWeight);
        take(d, "hessian", t.hessian);
        std::string dynamics = "explicit";
        take(d, "dynamics", dynamics);
        // musco track --verify: the forward simulation of the solution, judged by its drift.
        bool verify = false;
        double driftTolerance = cli::kDefaultDriftTolerance;
        std::optional<std::pair<double, double>> trackGains;
        take(d, "verify", verify);
        take(d, "drift_tolerance", driftTolerance);
        if (d.contains("track_gains") && !d["track_gains"].is_none()) {
          try {
            trackGains = d["track_gains"].cast<std::pair<double, double>>();
          } catch (const py::cast_error&) {
            throw py::type_error("track_gains: expected (KP, KD), two numbers");
          }
        }
        if (d.contains("weights") && !d["weights"].is_none()) {
          try {
            t.weights = d["weights"].cast<std::vector<std::pair<std::string, double>>>();
          } catch (const py::cast_error&) {
            throw py::type_error("weights: expected a dict of state path to weight");
          }
        }
        PythonProgress progress(callback);
        const IterationCallback onIteration = progress.callback();
        Table table, outputs;
        std::vector<std::string> notes;
        std::string failure;
        py::list errors;
        std::optional<cli::SolutionVerification> verification;
        {
          py::gil_scoped_release release;
          cli::resolveInverseProblemOptions(io);
          if (dynamics != "explicit" && dynamics != "implicit")
            throw InputError("--dynamics: expected explicit or implicit, got '" + dynamics + "'");
          t.problem = io.inverse;
          t.implicit = dynamics == "implicit";
          t.activationWeight = io.inverse.minimizeActivations;
          if (verify || trackGains) cli::checkDriftTolerance(driftTolerance);
          const ForwardOptions forward = forwardOptionsOf(trackGains);
          const auto c = prepareTrack(t);
          const SolveSolution s = solveTrack(*c, false, onIteration);
          table = makeTrackSolutionTable(*c, s);
          outputs = makeTrackOutputsTable(*c, s);
          notes = c->notes;
          if (!s.result.success)
            failure = cli::describeSolveFailure(s.result, {"max_iterations=", "max_time="},
                                                t.problem.maxIterations, t.problem.maxTime) +
                      cli::describeViolatedConstraints(*c->problem.transcription, s.result.x,
                                                       t.problem.constraintTolerance);
          if (verify || trackGains) {  // as `musco track --verify [--track-gains KP,KD]`
            verification =
                cli::verifySolutionForward(cli::makeTrackForwardProblem(*c, table, ""),
                                           cli::trackProblemLabel(*c), "", forward, driftTolerance);
          }
          py::gil_scoped_acquire acquire;
          for (const TrackingError& e : calcTrackingErrors(*c, s.trajectory))
            errors.append(py::make_tuple(e.coordinate, e.rotational, e.rms, e.max));
        }
        progress.rethrowIfStopped();
        py::dict out;
        out["table"] = tableToDict(table);
        out["outputs"] = tableToDict(outputs);
        out["notes"] = notes;
        out["failure"] = failure;
        out["tracking_errors"] = errors;
        if (verification) out["verification"] = driftReportDict(*verification);
        return out;
      },
      py::arg("options"), py::arg("callback") = py::none(),
      "Prepares and solves a tracking problem (musco track) and returns its tables.");
}

}  // namespace musco::python

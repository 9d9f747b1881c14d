// musco.solve: `musco solve PROBLEM.toml` (solve/solve_case.hpp), the GIL released, progress
// and Ctrl-C as for inverse (python_progress.hpp); with `verify`, `musco verify --problem`'s
// forward check of the solution (cli/solve_verification.hpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "bindings.hpp"
#include "cli/solve_failure.hpp"
#include "cli/solve_verification.hpp"
#include "common/error.hpp"
#include "drift_report.hpp"
#include "python_progress.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_case.hpp"
#include "solve/solve_solution.hpp"
#include "table_conversion.hpp"
#include "verify/solve_forward_problem.hpp"

namespace py = pybind11;

namespace musco::python {

void bindSolve(py::module_& m) {
  m.def(
      "solve_problem",
      [](const std::string& path, const py::object& callback, bool verify, double driftTolerance,
         std::optional<std::pair<double, double>> trackGains) {
        PythonProgress progress(callback);
        std::optional<cli::SolutionVerification> verification;
        const IterationCallback onIteration = progress.callback();
        Table table;
        SolveSolution s;
        std::vector<std::string> notes;
        std::string failure;
        {
          py::gil_scoped_release release;
          const bool check = verify || trackGains;
          if (check) cli::checkDriftTolerance(driftTolerance);
          const ForwardOptions options = forwardOptionsOf(trackGains);
          const ProblemFile file = readProblemFile(path);
          const auto prepared = prepareSolve(file);
          s = solveCase(*prepared, false, onIteration);
          table = makeSolveSolutionTable(*prepared, s);
          notes = prepared->notes;
          if (!s.result.success)
            failure = cli::describeSolveFailure(s.result,
                                                {"[solver] max-iterations", "[solver] max-time"},
                                                file.maxIterations, file.maxTime) +
                      cli::describeViolatedConstraints(*prepared->transcription, s.result.x,
                                                       file.constraintTolerance);
          if (check) {  // as `musco verify --problem PROBLEM.toml --solution SOL.sto`
            const auto forward = makeSolveForwardCase(path, "", table);
            verification =
                cli::verifySolutionForward(forward->problem, path, "", options, driftTolerance);
          }
        }
        progress.rethrowIfStopped();
        py::dict d;
        d["table"] = tableToDict(table);
        d["notes"] = notes;
        d["failure"] = failure;
        if (verification) d["verification"] = driftReportDict(*verification);
        return d;
      },
      py::arg("path"), py::arg("callback") = py::none(), py::arg("verify") = false,
      py::arg("drift_tolerance") = cli::kDefaultDriftTolerance, py::arg("track_gains") = py::none(),
      "Reads a problem file, solves it and returns the solution table dict (musco solve); with "
      "`verify` (or `track_gains`) also musco verify --problem's forward check.");
}

}  // namespace musco::python

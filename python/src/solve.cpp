// musco.solve: `musco solve PROBLEM.toml` (solve/solve_case.hpp), the GIL released, progress
// and Ctrl-C as for inverse (python_progress.hpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "cli/solve_failure.hpp"
#include "python_progress.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_case.hpp"
#include "solve/solve_solution.hpp"
#include "table_conversion.hpp"

namespace py = pybind11;

namespace musco::python {

void bindSolve(py::module_& m) {
  m.def(
      "solve_problem",
      [](const std::string& path, const py::object& callback) {
        PythonProgress progress(callback);
        const IterationCallback onIteration = progress.callback();
        Table table;
        SolveSolution s;
        std::vector<std::string> notes;
        std::string failure;
        {
          py::gil_scoped_release release;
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
        }
        progress.rethrowIfStopped();
        py::dict d;
        d["table"] = tableToDict(table);
        d["notes"] = notes;
        d["failure"] = failure;
        return d;
      },
      py::arg("path"), py::arg("callback") = py::none(),
      "Reads a problem file, solves it and returns the solution table dict (musco solve).");
}

}  // namespace musco::python

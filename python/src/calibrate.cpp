// musco.calibrate: `musco calibrate MANIFEST.toml` (cli/calibration_run.hpp, the same run the
// command makes), the GIL released, progress and Ctrl-C as for inverse (python_progress.hpp).
// Returns texts and tables; python/musco/calibrate.py writes the files the caller asks for.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "cli/calibration_manifest.hpp"
#include "cli/calibration_run.hpp"
#include "python_progress.hpp"
#include "table_conversion.hpp"

namespace py = pybind11;

namespace musco::python {

void bindCalibrate(py::module_& m) {
  m.def(
      "calibrate_manifest",
      [](const std::string& path, const py::object& callback) {
        PythonProgress progress(callback);
        const IterationCallback onIteration = progress.callback();
        cli::CalibrationRun run;
        {
          py::gil_scoped_release release;
          run = cli::runCalibration(cli::readCalibrationManifest(path), false, onIteration);
        }
        progress.rethrowIfStopped();
        py::dict d;
        d["success"] = run.success;
        d["summary"] = run.summary;
        d["estimates"] = run.estimates;
        d["calibrated_model"] = run.calibratedModel;
        d["model"] = run.modelPath;
        d["failure"] = run.failure;
        py::list solutions;
        for (size_t i = 0; i < run.trialSolutions.size(); ++i)
          solutions.append(py::make_tuple(run.trialNames[i], tableToDict(run.trialSolutions[i])));
        d["solutions"] = solutions;
        return d;
      },
      py::arg("path"), py::arg("callback") = py::none(),
      "Reads a calibration manifest, solves it and returns the estimates, the calibrated model's "
      "text and each trial's solution table (musco calibrate).");
}

}  // namespace musco::python

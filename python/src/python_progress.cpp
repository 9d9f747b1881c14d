#include "python_progress.hpp"

namespace py = pybind11;

namespace musco::python {

IterationCallback PythonProgress::callback() {
  return [this](const IterationInfo& info) {
    py::gil_scoped_acquire acquire;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!callback_.is_none()) {
        py::dict d;
        d["iteration"] = info.iteration;
        d["restoration"] = info.restoration;
        d["objective"] = info.objective;
        d["primal_infeasibility"] = info.primalInfeasibility;
        d["dual_infeasibility"] = info.dualInfeasibility;
        d["barrier_parameter"] = info.barrierParameter;
        callback_(d);
      }
      return true;
    } catch (...) {
      stopped_ = std::current_exception();
      return false;
    }
  };
}

void PythonProgress::rethrowIfStopped() {
  if (stopped_) std::rethrow_exception(stopped_);
}

}  // namespace musco::python
